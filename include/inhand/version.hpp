// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The library's version: the one place it is written. CMake's project(VERSION)
/// reads the three macros below, so the installed package, inhandConfigVersion.cmake
/// and inhand.pc all report this number, and a project that copies the headers
/// has it too.
#pragma once

/// Major version: changes when the API changes incompatibly.
#define INHAND_VERSION_MAJOR 0
/// Minor version: changes when features are added compatibly.
#define INHAND_VERSION_MINOR 1
/// Patch version: changes with fixes only.
#define INHAND_VERSION_PATCH 0

/// The version as one integer, major * 10000 + minor * 100 + patch (0.1.0 -> 100),
/// for preprocessor comparisons: `#if INHAND_VERSION >= 100`.
#define INHAND_VERSION (INHAND_VERSION_MAJOR * 10000 + INHAND_VERSION_MINOR * 100 + INHAND_VERSION_PATCH)

/// @cond INHAND_INTERNAL
#define INHAND_VERSION_STR_IMPL(x) #x
#define INHAND_VERSION_STR(x) INHAND_VERSION_STR_IMPL(x)
/// @endcond

namespace inhand {

/// The major version, as a constant expression.
inline constexpr int kVersionMajor = INHAND_VERSION_MAJOR;
/// The minor version, as a constant expression.
inline constexpr int kVersionMinor = INHAND_VERSION_MINOR;
/// The patch version, as a constant expression.
inline constexpr int kVersionPatch = INHAND_VERSION_PATCH;
/// The version as "major.minor.patch", e.g. "0.1.0".
inline constexpr const char kVersionString[] = INHAND_VERSION_STR(INHAND_VERSION_MAJOR) "." INHAND_VERSION_STR(
    INHAND_VERSION_MINOR) "." INHAND_VERSION_STR(INHAND_VERSION_PATCH);

}  // namespace inhand
