#pragma once
/// @file
/// @brief The one check every input file gets before it is opened, and the
/// one checked write every output file gets.
///
/// Readers refuse anything but a regular file of a bounded size, so a read can
/// neither block (a FIFO) nor run without end (/dev/zero); writers check every
/// write and the close, so a full disk is an error, not a truncated file.

#include <cstdint>
#include <string>

namespace eikon::fml_io {

/// Size limits by kind: far above real data (the largest LASA file is under
/// 1 MiB, a 64^4 model field 128 MiB), low enough that a wrong file (a disk
/// image, /dev/zero) is refused at once instead of read until memory runs out.
inline constexpr std::uintmax_t maxTextInputBytes = std::uintmax_t{1} << 30;   // CSV, .mat, PNG: 1 GiB
inline constexpr std::uintmax_t maxJsonInputBytes = std::uintmax_t{64} << 20;  // model.json: 64 MiB
inline constexpr std::uintmax_t maxArrayInputBytes = std::uintmax_t{64} << 30; // .npy: 64 GiB (and the memory guard)

/// @brief Throws unless @p path names a regular file (symbolic links to one
/// are followed) of at most @p maxBytes: a directory, FIFO, socket or device
/// is refused before it is opened. One stat(2) call.
/// @param what names the input ("--demos", "speed file") for the message.
/// @throw eikon::IoError naming @p what, the path and what it is instead.
void requireInputFile(const std::string& path, std::uintmax_t maxBytes, const std::string& what = "input");

/// @brief Writes @p bytes to exactly @p path (created or truncated), checking
/// every write and the close.
/// @throw eikon::IoError naming @p path and the reason ("No space left on device").
void writeFileChecked(const std::string& path, const std::string& bytes);

}  // namespace eikon::fml_io
