#include "rhap/io/npy.h"

#include <bit>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "rhap/core/memory_limit.h"
#include "rhap/io/output_files.h"

namespace rhap::io {

static_assert(std::endian::native == std::endian::little,
              "rhap's .npy reader copies little-endian element bytes as they are");

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicBytes = 6;
constexpr size_t kAlign = 64;
constexpr const char* kAllowedDescr =
    "'|u1' (uint8), '|b1' (bool, read as uint8), '<i4' (int32), '<f4' (float32), '<f8' (float64)";

// One parsed value of the header dict: a string, a bool or a tuple of integers.
struct HeaderValue {
  enum Kind { kString, kBool, kTuple } kind = kString;
  std::string text;
  bool flag = false;
  std::vector<int64_t> ints;
};

// A tiny parser for the Python dict literal NumPy writes: string keys; values are quoted
// strings, True/False or tuples of non-negative integers (an optional trailing 'L' is accepted).
class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& path) : s_(text), path_(path) {}

  std::map<std::string, HeaderValue> parse() {
    std::map<std::string, HeaderValue> out;
    skip_ws();
    expect('{');
    skip_ws();
    while (peek() != '}') {
      const std::string key = parse_string();
      skip_ws();
      expect(':');
      skip_ws();
      if (out.count(key)) fail("key '" + key + "' appears twice");
      out[key] = parse_value(key);
      skip_ws();
      if (peek() == ',') {
        ++i_;
        skip_ws();
      } else if (peek() != '}') {
        fail("expected ',' or '}' after the value of '" + key + "'");
      }
    }
    ++i_;
    skip_ws();
    if (i_ != s_.size()) fail("unexpected text after the closing '}'");
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_ + ": malformed .npy header dict (" + what + " at character " +
                std::to_string(i_) + " of \"" + printable() + "\"); expected a dict like " +
                "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }");
  }
  std::string printable() const {
    std::string t;
    for (char c : s_) {
      if (c == '\n') {
        t += "\\n";
      } else if (std::isprint(static_cast<unsigned char>(c))) {
        t += c;
      } else {
        t += '?';
      }
      if (t.size() > 200) {
        t += "...";
        break;
      }
    }
    while (!t.empty() && t.back() == ' ') t.pop_back();
    return t;
  }
  char peek() const {
    if (i_ >= s_.size()) fail("unexpected end of header");
    return s_[i_];
  }
  void skip_ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  std::string parse_string() {
    const char q = peek();
    if (q != '\'' && q != '"') fail("expected a quoted string");
    ++i_;
    std::string out;
    while (peek() != q) out += s_[i_++];
    ++i_;
    return out;
  }
  HeaderValue parse_value(const std::string& key) {
    HeaderValue v;
    const char c = peek();
    if (c == '\'' || c == '"') {
      v.kind = HeaderValue::kString;
      v.text = parse_string();
    } else if (s_.compare(i_, 4, "True") == 0) {
      v.kind = HeaderValue::kBool;
      v.flag = true;
      i_ += 4;
    } else if (s_.compare(i_, 5, "False") == 0) {
      v.kind = HeaderValue::kBool;
      v.flag = false;
      i_ += 5;
    } else if (c == '(') {
      v.kind = HeaderValue::kTuple;
      ++i_;
      skip_ws();
      while (peek() != ')') {
        v.ints.push_back(parse_int(key));
        skip_ws();
        if (peek() == ',') {
          ++i_;
          skip_ws();
        } else if (peek() != ')') {
          fail("expected ',' or ')' in the tuple of '" + key + "'");
        }
      }
      ++i_;
    } else if (c == '[' && key == "descr") {
      throw Error(path_ + ": structured dtypes (a list as 'descr') are not supported; allowed: " +
                  std::string(kAllowedDescr));
    } else {
      fail("unexpected value for '" + key + "'");
    }
    return v;
  }
  int64_t parse_int(const std::string& key) {
    if (!std::isdigit(static_cast<unsigned char>(peek()))) {
      fail("expected a non-negative integer in the tuple of '" + key + "'");
    }
    int64_t v = 0;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) {
      const int d = s_[i_] - '0';
      if (v > (std::numeric_limits<int64_t>::max() - d) / 10) fail("integer too large");
      v = v * 10 + d;
      ++i_;
    }
    if (i_ < s_.size() && (s_[i_] == 'L' || s_[i_] == 'l')) ++i_;
    return v;
  }

  const std::string& s_;
  const std::string& path_;
  size_t i_ = 0;
};

// Maps a descr string ('<f8') to an rhap dtype name, with the errors the format allows.
std::string dtype_from_descr(const std::string& descr, const std::string& path) {
  if (descr.size() < 3) {
    throw Error(path + ": unsupported dtype '" + descr + "'; allowed: " + kAllowedDescr);
  }
  const char order = descr[0];
  const std::string kind = descr.substr(1);
  std::string name;
  if (kind == "u1" || kind == "b1") {
    name = "uint8";
  } else if (kind == "i4") {
    name = "int32";
  } else if (kind == "f4") {
    name = "float32";
  } else if (kind == "f8") {
    name = "float64";
  }
  if (name.empty() || (order != '<' && order != '>' && order != '|' && order != '=')) {
    throw Error(path + ": unsupported dtype '" + descr + "'; allowed: " + kAllowedDescr);
  }
  const bool one_byte = kind == "u1" || kind == "b1";
  if (!one_byte && order == '>') {
    throw Error(path + ": dtype '" + descr + "' is big-endian; only little-endian ('<') data is " +
                "supported (convert with arr.astype('<" + kind + "'))");
  }
  if (!one_byte && order == '|') {
    throw Error(path + ": dtype '" + descr + "' has no byte order; multi-byte dtypes need '<'");
  }
  return name;
}

std::string descr_of(const std::string& dtype) {
  if (dtype == "uint8") return "|u1";
  if (dtype == "int32") return "<i4";
  if (dtype == "float32") return "<f4";
  if (dtype == "float64") return "<f8";
  throw Error("npy: unsupported dtype name '" + dtype +
              "'; allowed: uint8, int32, float32, float64");
}

uint64_t read_le(const unsigned char* p, int n) {
  uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// Product of the axes, throwing when it overflows int64.
int64_t checked_count(const std::vector<int64_t>& shape, const std::string& path) {
  int64_t n = 1;
  for (int64_t s : shape) {
    if (s != 0 && n > std::numeric_limits<int64_t>::max() / s) {
      throw Error(path + ": shape " + detail::npy_shape_string(shape) +
                  " has more elements than fit in 64 bits");
    }
    n *= s;
  }
  return n;
}

}  // namespace

int64_t NpyArray::count() const {
  int64_t n = 1;
  for (int64_t s : shape) n *= s;
  return n;
}

size_t NpyArray::element_bytes() const { return npy_element_bytes(dtype); }

size_t npy_element_bytes(const std::string& dtype) {
  if (dtype == "uint8") return 1;
  if (dtype == "int32" || dtype == "float32") return 4;
  if (dtype == "float64") return 8;
  throw Error("npy: unsupported dtype name '" + dtype +
              "'; allowed: uint8, int32, float32, float64");
}

NpyArray read_npy(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": .npy file not found");
  if (fs::is_directory(path, ec)) throw Error(path + ": is a directory, not a .npy file");
  const uint64_t file_bytes = fs::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read the file size (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the .npy file for reading");

  // Magic, version, header length.
  unsigned char pre[12] = {};
  in.read(reinterpret_cast<char*>(pre), 10);
  if (in.gcount() < static_cast<std::streamsize>(kMagicBytes) ||
      std::memcmp(pre, kMagic, kMagicBytes) != 0) {
    throw Error(path + ": bad magic; a .npy file starts with \"\\x93NUMPY\" (is it a .npz or " +
                "text file?)");
  }
  if (in.gcount() < 10) throw Error(path + ": truncated .npy preamble (file is too short)");
  const int major = pre[6], minor = pre[7];
  if (!((major == 1 || major == 2) && minor == 0)) {
    throw Error(path + ": unsupported .npy format version " + std::to_string(major) + "." +
                std::to_string(minor) + "; supported: 1.0 and 2.0");
  }
  uint64_t header_len = 0;
  size_t prefix = 10;
  if (major == 1) {
    header_len = read_le(pre + 8, 2);
  } else {
    in.read(reinterpret_cast<char*>(pre + 10), 2);
    if (in.gcount() < 2) throw Error(path + ": truncated .npy preamble (file is too short)");
    header_len = read_le(pre + 8, 4);
    prefix = 12;
  }
  if (prefix + header_len > file_bytes) {
    throw Error(path + ": truncated header: it declares " + std::to_string(header_len) +
                " bytes but the file has only " + std::to_string(file_bytes - prefix) +
                " after the preamble");
  }
  std::string header(static_cast<size_t>(header_len), '\0');
  in.read(header.data(), static_cast<std::streamsize>(header_len));
  if (static_cast<uint64_t>(in.gcount()) != header_len) {
    throw Error(path + ": could not read the " + std::to_string(header_len) + "-byte header");
  }

  // Header dict.
  const auto dict = HeaderParser(header, path).parse();
  for (const auto& [key, value] : dict) {
    if (key != "descr" && key != "fortran_order" && key != "shape") {
      throw Error(path + ": malformed .npy header dict: unknown key '" + key +
                  "'; allowed keys: 'descr', 'fortran_order', 'shape'");
    }
  }
  auto need = [&](const char* key, HeaderValue::Kind kind, const char* what) -> const HeaderValue& {
    auto it = dict.find(key);
    if (it == dict.end()) {
      throw Error(path + ": malformed .npy header dict: missing key '" + key + "'");
    }
    if (it->second.kind != kind) {
      throw Error(path + ": malformed .npy header dict: '" + key + "' must be " + what);
    }
    return it->second;
  };
  NpyArray out;
  out.dtype = dtype_from_descr(need("descr", HeaderValue::kString, "a string").text, path);
  if (need("fortran_order", HeaderValue::kBool, "True or False").flag) {
    throw Error(path + ": fortran_order is True; rhap needs C order (save with " +
                "np.save(path, np.ascontiguousarray(a)))");
  }
  out.shape = need("shape", HeaderValue::kTuple, "a tuple of integers").ints;
  if (out.shape.empty() || out.shape.size() > 3) {
    throw Error(path + ": array has rank " + std::to_string(out.shape.size()) + " (shape " +
                detail::npy_shape_string(out.shape) + "); rhap reads arrays of rank 1 to 3");
  }

  // Body.
  const int64_t n = checked_count(out.shape, path);
  const size_t eb = npy_element_bytes(out.dtype);
  check_allocation(static_cast<uint64_t>(n), eb,
                   path + ": .npy array of shape " + detail::npy_shape_string(out.shape));
  const uint64_t expected = static_cast<uint64_t>(n) * eb;
  const uint64_t actual = file_bytes - prefix - header_len;
  if (actual < expected) {
    throw Error(path + ": truncated body: shape " + detail::npy_shape_string(out.shape) + " of " +
                out.dtype + " needs " + std::to_string(expected) + " bytes but the file has " +
                std::to_string(actual));
  }
  if (actual > expected) {
    throw Error(path + ": " + std::to_string(actual - expected) +
                " unexpected bytes after the array data (shape " +
                detail::npy_shape_string(out.shape) + " of " + out.dtype + " needs " +
                std::to_string(expected) + " bytes, the file has " + std::to_string(actual) + ")");
  }
  out.bytes.resize(static_cast<size_t>(expected));
  in.read(reinterpret_cast<char*>(out.bytes.data()), static_cast<std::streamsize>(expected));
  if (static_cast<uint64_t>(in.gcount()) != expected) {
    throw Error(path + ": read error in the array data (expected " + std::to_string(expected) +
                " bytes, got " + std::to_string(in.gcount()) + ")");
  }
  return out;
}

void write_npy(const std::string& path, const NpyArray& array) {
  const std::string descr = descr_of(array.dtype);
  if (array.shape.empty() || array.shape.size() > 3) {
    throw Error(path + ": cannot write an array of rank " + std::to_string(array.shape.size()) +
                "; rhap writes arrays of rank 1 to 3");
  }
  for (int64_t s : array.shape) {
    if (s < 0) {
      throw Error(path + ": cannot write shape " + detail::npy_shape_string(array.shape) +
                  " (negative axis)");
    }
  }
  const int64_t n = checked_count(array.shape, path);
  const uint64_t expected = static_cast<uint64_t>(n) * npy_element_bytes(array.dtype);
  if (array.bytes.size() != expected) {
    throw Error(path + ": cannot write: shape " + detail::npy_shape_string(array.shape) + " of " +
                array.dtype + " needs " + std::to_string(expected) + " bytes but the array holds " +
                std::to_string(array.bytes.size()));
  }
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (";
  for (size_t a = 0; a < array.shape.size(); ++a) {
    header += std::to_string(array.shape[a]);
    if (a + 1 < array.shape.size() || array.shape.size() == 1) header += ",";
    if (a + 1 < array.shape.size()) header += " ";
  }
  header += "), }";
  // Pad with spaces and a final newline so that preamble + header is a multiple of 64 bytes.
  int major = 1;
  size_t prefix = 10;
  size_t total = prefix + header.size() + 1;
  size_t padded = (total + kAlign - 1) / kAlign * kAlign;
  if (padded - prefix > 65535) {
    major = 2;
    prefix = 12;
    total = prefix + header.size() + 1;
    padded = (total + kAlign - 1) / kAlign * kAlign;
  }
  header.append(padded - total, ' ');
  header += '\n';

  // Written under a temporary name and renamed: an interrupted write leaves no truncated file.
  write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open the file for writing");
    unsigned char pre[12];
    std::memcpy(pre, kMagic, kMagicBytes);
    pre[6] = static_cast<unsigned char>(major);
    pre[7] = 0;
    const uint64_t len = header.size();
    for (size_t i = 0; i < prefix - 8; ++i) pre[8 + i] = static_cast<unsigned char>(len >> (8 * i));
    out.write(reinterpret_cast<const char*>(pre), static_cast<std::streamsize>(prefix));
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    if (!array.bytes.empty()) {
      out.write(reinterpret_cast<const char*>(array.bytes.data()),
                static_cast<std::streamsize>(array.bytes.size()));
    }
    out.close();
    if (!out) throw Error(path + ": write failed (disk full or no permission?)");
  });
}

namespace detail {

std::string npy_shape_string(const std::vector<int64_t>& shape) {
  std::string s = "(";
  for (size_t a = 0; a < shape.size(); ++a) {
    if (a) s += ", ";
    s += std::to_string(shape[a]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

std::string npy_index_string(const std::vector<int64_t>& shape, int64_t flat) {
  std::vector<int64_t> idx(shape.size());
  for (size_t a = shape.size(); a-- > 0;) {
    idx[a] = shape[a] > 0 ? flat % shape[a] : 0;
    if (shape[a] > 0) flat /= shape[a];
  }
  std::string s = "[";
  for (size_t a = 0; a < idx.size(); ++a) {
    if (a) s += ", ";
    s += std::to_string(idx[a]);
  }
  return s + "]";
}

template <int D>
grid::GridGeometry<D> npy_grid_geometry(const NpyArray& array, const grid::GridGeometry<D>& g,
                                        const std::string& path) {
  if (static_cast<int>(array.shape.size()) != D) {
    throw Error(path + ": array has rank " + std::to_string(array.shape.size()) + " (shape " +
                npy_shape_string(array.shape) + ") but a " + std::to_string(D) +
                "-D grid needs rank " + std::to_string(D) +
                (D == 3 ? " with shape (nz, ny, nx)" : " with shape (ny, nx)"));
  }
  grid::GridGeometry<D> out = g;
  for (int a = 0; a < D; ++a) {
    const int64_t s = array.shape[D - 1 - a];
    if (s < 1) {
      throw Error(path + ": array shape " + npy_shape_string(array.shape) +
                  " has a zero-sized axis; a grid needs at least 1 voxel per axis");
    }
    out.size[a] = s;
  }
  if (!g.size.isZero() && g.size != out.size) {
    std::vector<int64_t> want(D);
    for (int a = 0; a < D; ++a) want[D - 1 - a] = g.size[a];
    throw Error(path + ": array shape " + npy_shape_string(array.shape) +
                " differs from the expected grid shape " + npy_shape_string(want));
  }
  out.validate(path);
  return out;
}

template grid::GridGeometry<2> npy_grid_geometry<2>(const NpyArray&, const grid::GridGeometry<2>&,
                                                    const std::string&);
template grid::GridGeometry<3> npy_grid_geometry<3>(const NpyArray&, const grid::GridGeometry<3>&,
                                                    const std::string&);

}  // namespace detail
}  // namespace rhap::io
