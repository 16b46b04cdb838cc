#include "eikon/fml_io/npy_io.hpp"
#include "eikon/fml_io/checked_files.hpp"

#include "eikon/error.hpp"

#include <xtensor/xadapt.hpp>
#include <xtensor/xnpy.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>

namespace eikon::fml_io {

namespace {

// The reader is eikon's own rather than xtensor's load_npy_file: that one
// trusts the file (it allocates the header length and the shape's byte count
// it claims, reads past short headers and wraps negative or overflowing
// extents), and .npy files come from users. Here every size is checked against
// the file's own size before anything is allocated, so a reader never asks for
// more memory than the file could fill.

[[noreturn]] void bad(const std::string& path, const std::string& problem) {
  throw IoError("'" + path + "' is not a readable .npy file (" + problem + ")");
}

// A cursor over the header dict, a Python literal such as
// {'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }
struct HeaderParser {
  std::string_view text;
  const std::string& path;
  std::size_t pos = 0;

  void skipSpace() {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\n' || text[pos] == '\r')) ++pos;
  }
  bool accept(char c) {
    skipSpace();
    if (pos < text.size() && text[pos] == c) {
      ++pos;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) bad(path, std::string("header: expected '") + c + "' at offset " + std::to_string(pos));
  }
  std::string quoted() {
    skipSpace();
    if (pos >= text.size() || (text[pos] != '\'' && text[pos] != '"')) {
      bad(path, "header: expected a quoted string at offset " + std::to_string(pos));
    }
    const char quote = text[pos++];
    const std::size_t close = text.find(quote, pos);
    if (close == std::string_view::npos) bad(path, "header: unterminated string");
    std::string out(text.substr(pos, close - pos));
    pos = close + 1;
    return out;
  }
  bool boolean() {
    skipSpace();
    for (const auto& [word, value] : {std::pair<std::string_view, bool>{"True", true}, {"False", false}}) {
      if (text.substr(pos, word.size()) == word) {
        pos += word.size();
        return value;
      }
    }
    bad(path, "header: fortran_order must be True or False");
  }
  std::vector<std::uint64_t> shape() {
    expect('(');
    std::vector<std::uint64_t> out;
    while (!accept(')')) {
      skipSpace();
      std::uint64_t e = 0;
      const auto [end, ec] = std::from_chars(text.data() + pos, text.data() + text.size(), e);
      if (ec != std::errc{} || end == text.data() + pos) {
        bad(path, "header: the shape must be a tuple of non-negative integers");
      }
      pos = static_cast<std::size_t>(end - text.data());
      out.push_back(e);
      if (out.size() > 32) bad(path, "header: more than 32 dimensions");
      if (!accept(',')) {
        expect(')');
        break;
      }
    }
    return out;
  }
};

template <class T>
void fromLittleEndian(const char* bytes, std::size_t count, double* out) {
  for (std::size_t k = 0; k < count; ++k) {
    char b[sizeof(T)];
    std::memcpy(b, bytes + k * sizeof(T), sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    out[k] = static_cast<double>(v);
  }
}

}  // namespace

NpyArray readNpy(const std::string& path) {
  requireInputFile(path, maxArrayInputBytes, ".npy array");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw IoError("cannot open '" + path + "'");
  stream.seekg(0, std::ios::end);
  const std::streamoff fileSize = stream.tellg();
  stream.seekg(0, std::ios::beg);
  if (!stream || fileSize < 0) throw IoError("cannot read '" + path + "'");
  const auto size = static_cast<std::uint64_t>(fileSize);

  // Magic, version, header length (2 bytes in version 1, 4 in 2 and 3).
  char prefix[12] = {};
  stream.read(prefix, 10);
  if (!stream || std::memcmp(prefix, "\x93NUMPY", 6) != 0) bad(path, "no .npy magic string");
  const int major = static_cast<unsigned char>(prefix[6]);
  if (major < 1 || major > 3 || prefix[7] != 0) {
    bad(path, "unsupported format version " + std::to_string(major) + "." +
                  std::to_string(static_cast<unsigned char>(prefix[7])));
  }
  std::uint64_t headerLength = 0, headerStart = 10;
  const auto byte = [&](int k) { return static_cast<std::uint64_t>(static_cast<unsigned char>(prefix[k])); };
  if (major == 1) {
    headerLength = byte(8) | byte(9) << 8;
  } else {
    stream.read(prefix + 10, 2);
    if (!stream) bad(path, "the header is cut short");
    headerLength = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24;
    headerStart = 12;
  }
  if (headerLength > size - headerStart) {
    bad(path, "its header claims " + std::to_string(headerLength) + " bytes, more than the file holds");
  }
  std::string header(static_cast<std::size_t>(headerLength), '\0');
  stream.read(header.data(), static_cast<std::streamsize>(headerLength));
  if (!stream) bad(path, "the header is cut short");

  std::string descr;
  bool fortran = false, haveDescr = false, haveOrder = false, haveShape = false;
  std::vector<std::uint64_t> extents;
  HeaderParser p{header, path};
  p.expect('{');
  while (!p.accept('}')) {
    const std::string key = p.quoted();
    p.expect(':');
    if (key == "descr") {
      descr = p.quoted();
      haveDescr = true;
    } else if (key == "fortran_order") {
      fortran = p.boolean();
      haveOrder = true;
    } else if (key == "shape") {
      extents = p.shape();
      haveShape = true;
    } else {
      bad(path, "header: unknown key '" + key + "'");
    }
    if (!p.accept(',')) {
      p.expect('}');
      break;
    }
  }
  if (!(haveDescr && haveOrder && haveShape)) bad(path, "header: 'descr', 'fortran_order' and 'shape' are all required");

  std::size_t itemSize = 0;
  if (descr == "<f8") itemSize = 8;
  if (descr == "<f4") itemSize = 4;
  if (itemSize == 0) throw IoError("'" + path + "' holds dtype " + descr + "; expected float32 or float64");

  // The element count, bounded by the bytes after the header before anything is allocated.
  const std::uint64_t available = size - headerStart - headerLength;
  std::uint64_t count = 1;
  bool tooBig = false;
  for (std::uint64_t e : extents) {
    if (e != 0 && count > std::numeric_limits<std::uint64_t>::max() / e) tooBig = true;
    count = tooBig ? 0 : count * e;
  }
  if (!tooBig && std::find(extents.begin(), extents.end(), 0) != extents.end()) count = 0;
  if (tooBig || count > available / itemSize ||
      count > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    std::string shapeText;
    for (std::uint64_t e : extents) {
      if (!shapeText.empty()) shapeText += 'x';
      shapeText += std::to_string(e);
    }
    throw IoError("'" + path + "' is truncated: its data is shorter than its header says (shape " +
                  (shapeText.empty() ? "()" : shapeText) + " of " + descr + ", " + std::to_string(available) +
                  " bytes of data)");
  }

  std::vector<char> raw(static_cast<std::size_t>(count * itemSize));
  stream.read(raw.data(), static_cast<std::streamsize>(raw.size()));
  if (!stream) throw IoError("'" + path + "' is truncated: its data is shorter than its header says");
  NpyArray out;
  for (std::uint64_t e : extents) out.shape.push_back(static_cast<std::int64_t>(e));
  std::vector<double> file(static_cast<std::size_t>(count));
  if (itemSize == 8) fromLittleEndian<double>(raw.data(), file.size(), file.data());
  if (itemSize == 4) fromLittleEndian<float>(raw.data(), file.size(), file.data());
  if (!fortran || extents.size() < 2 || count == 0) {
    out.values = std::move(file);
    return out;
  }
  // Fortran order: visit the cells in C order, keeping the Fortran offset.
  const std::size_t rank = extents.size();
  std::vector<std::uint64_t> stride(rank, 1), cell(rank, 0);
  for (std::size_t a = 1; a < rank; ++a) stride[a] = stride[a - 1] * extents[a - 1];
  out.values.resize(file.size());
  std::uint64_t offset = 0;
  for (double& v : out.values) {
    v = file[static_cast<std::size_t>(offset)];
    for (std::size_t a = rank; a-- > 0;) {
      offset += stride[a];
      if (++cell[a] < extents[a]) break;
      offset -= stride[a] * extents[a];
      cell[a] = 0;
    }
  }
  return out;
}

namespace {

template <class ValueT>
void writeNpyOf(const std::string& path, const std::vector<std::int64_t>& shape, const ValueT* values) {
  std::vector<std::size_t> extents(shape.begin(), shape.end());
  std::size_t count = 1;
  for (std::size_t e : extents) count *= e;
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  if (!stream) throw IoError("cannot write '" + path + "'");
  try {
    // xnpy's writer does not check the stream; this function does.
    xt::detail::dump_npy_stream(stream, xt::adapt(values, count, xt::no_ownership(), extents));
  } catch (const std::exception& e) {
    throw IoError("cannot write '" + path + "' (" + e.what() + ")");
  }
  stream.flush();
  if (!stream) throw IoError("cannot write '" + path + "': the write failed (disk full?)");
  stream.close();
  if (!stream) throw IoError("cannot write '" + path + "': closing it failed");
}

}  // namespace

void writeNpy(const std::string& path, const std::vector<std::int64_t>& shape, const double* values) {
  writeNpyOf(path, shape, values);
}

void writeNpy(const std::string& path, const std::vector<std::int64_t>& shape, const float* values) {
  writeNpyOf(path, shape, values);
}

NpyArray readNpyOfShape(const std::string& path, const std::vector<std::int64_t>& shape, std::string_view what) {
  NpyArray a = readNpy(path);
  if (a.shape != shape) {
    auto text = [](const std::vector<std::int64_t>& s) {
      std::string out;
      for (std::size_t k = 0; k < s.size(); ++k) out.append(k > 0 ? "x" : "").append(std::to_string(s[k]));
      return out.empty() ? std::string("()") : out;
    };
    std::string message(what);
    message.append(" '").append(path).append("' has shape ").append(text(a.shape)).append(" but the grid is ");
    throw InvalidArgument(message.append(text(shape)));
  }
  return a;
}

}  // namespace eikon::fml_io
