# The SOLT ParaView plugin: server-manager XML over the SOLT::Filters module built by
# the top-level CMakeLists.txt (no MODULE_FILES: the module already exists).
paraview_add_plugin(SOLTPlugin
  VERSION            "${PROJECT_VERSION}"
  MODULES            SOLT::Filters
  SERVER_MANAGER_XML SOLTFilters.xml)
