#pragma once

// Status helpers missing from Debian 12's Abseil (20220623): names follow Abseil's so a later
// swap to absl/status/status_macros.h is mechanical.

#include <cstdio>
#include <cstdlib>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

/// Aborts (in every build type) with file, line and the condition when `cond` is false. For
/// broken invariants only, never for bad input: bad input gets an absl::Status.
#define FITGRASP_DEMAND(cond)                                                                 \
  do {                                                                                        \
    if (!(cond)) {                                                                            \
      std::fprintf(stderr, "%s:%d: FITGRASP_DEMAND failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (false)

/// Returns the status of `expr` from the enclosing function when it is not OK.
#define FITGRASP_RETURN_IF_ERROR(expr)                   \
  do {                                                   \
    const absl::Status fitgrasp_status_ = (expr);        \
    if (!fitgrasp_status_.ok()) return fitgrasp_status_; \
  } while (false)

#define FITGRASP_STATUS_CONCAT_INNER_(a, b) a##b
#define FITGRASP_STATUS_CONCAT_(a, b) FITGRASP_STATUS_CONCAT_INNER_(a, b)

/// `FITGRASP_ASSIGN_OR_RETURN(auto x, MakeX());` declares/assigns `x` from a StatusOr, or
/// returns its status from the enclosing function.
#define FITGRASP_ASSIGN_OR_RETURN(lhs, expr) \
  FITGRASP_ASSIGN_OR_RETURN_IMPL_(FITGRASP_STATUS_CONCAT_(fitgrasp_statusor_, __LINE__), lhs, expr)
#define FITGRASP_ASSIGN_OR_RETURN_IMPL_(statusor, lhs, expr) \
  auto statusor = (expr);                                    \
  if (!statusor.ok()) return std::move(statusor).status();   \
  lhs = std::move(statusor).value()
