#pragma once
/// @file inline.hpp
/// @brief COOPDYN_INLINE: how the evaluation paths are inlined.
///
/// A model state (PaperStateT, PinnedStateT) computes its shared terms on
/// construction; when the construction and the method read are inlined into
/// the caller, the terms the caller does not read are dead code, and when
/// they are calls, every term is computed and stored. GCC declines some of
/// these inlines on its own (the sin/cos series, the state's constructor,
/// Eigen's comma initializer), so the evaluation paths are always inlined
/// (bench/PERFORMANCE.md, "The model class").

#include <Eigen/Core>

/// Always inline (GCC, Clang: __attribute__((always_inline)); MSVC: __forceinline).
#define COOPDYN_INLINE EIGEN_ALWAYS_INLINE
