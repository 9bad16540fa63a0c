// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTCoreExport.h
 * @brief SOLT_CORE_EXPORT: empty. SOLT::Core is a static library linked privately into
 * the SOLT::Filters module (hidden visibility): nothing of it is exported from the module,
 * and a program that uses the core links SOLT::Core itself.
 */
#ifndef solt_SOLTCoreExport_h
#define solt_SOLTCoreExport_h

#define SOLT_CORE_EXPORT

#endif
