// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTCoreExport.h
 * @brief Export macro of the VTK-free core. The core is compiled into the SOLT::Filters
 * library (target `Filters`, so CMake defines `Filters_EXPORTS` while building it) but
 * must not include the module's generated export header, which pulls in VTK headers.
 */
#ifndef solt_SOLTCoreExport_h
#define solt_SOLTCoreExport_h

#if defined(_WIN32)
#if defined(Filters_EXPORTS)
#define SOLT_CORE_EXPORT __declspec(dllexport)
#else
#define SOLT_CORE_EXPORT __declspec(dllimport)
#endif
#else
#define SOLT_CORE_EXPORT __attribute__((visibility("default")))
#endif

#endif
