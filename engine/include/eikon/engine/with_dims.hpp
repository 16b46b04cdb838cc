#pragma once
/// @file
/// @brief Choosing the compile-time dimension N from a run-time one, at the edge
/// (command line, files): the one switch over 2, 3 and 4.

#include "eikon/error.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace eikon::engine {

/// @brief Calls `fn.template operator()<N>()` with N = @p dims, for a template
/// lambda `[&]<int N>() { ... }`, and returns what it returns (the same type for
/// every N).
/// @param what names the source of @p dims in the error ("--grid 10", "demos.csv").
/// @throw eikon::InvalidArgument "<what>: D dimensions; eikon works in 2 to 4"
///        unless 2 <= @p dims <= 4; whatever @p fn throws.
template <class FnT>
decltype(auto) withDims(std::int64_t dims, std::string_view what, FnT&& fn) {
  switch (dims) {
    case 2: return std::forward<FnT>(fn).template operator()<2>();
    case 3: return std::forward<FnT>(fn).template operator()<3>();
    case 4: return std::forward<FnT>(fn).template operator()<4>();
    default: break;
  }
  std::string message(what);
  message.append(": ").append(std::to_string(dims)).append(" dimensions; eikon works in 2 to 4");
  throw InvalidArgument(message);
}

}  // namespace eikon::engine
