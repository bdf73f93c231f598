#include "hairgan/core/npy.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"

namespace hairgan {

namespace {

constexpr char kMagic[] = "\x93NUMPY";

size_t ElementSize(NpyType t) { return t == NpyType::kFloat32 ? 4 : 1; }

const char* Descr(NpyType t) {
  switch (t) {
    case NpyType::kFloat32:
      return "<f4";
    case NpyType::kInt8:
      return "|i1";
    case NpyType::kUint8:
      return "|u1";
  }
  return "";
}

int64_t Product(const std::vector<int64_t>& shape) {
  int64_t n = 1;
  for (int64_t s : shape) n *= s;
  return n;
}

void WriteNpyBytes(const std::string& path, const std::vector<int64_t>& shape, NpyType type,
                   const void* data) {
  for (int64_t s : shape) CheckArgument(s >= 0, path + ": negative array dimension");
  std::ostringstream header;
  header << "{'descr': '" << Descr(type) << "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < shape.size(); ++i)
    header << shape[i] << (shape.size() == 1 || i + 1 < shape.size() ? ", " : "");
  header << "), }";
  std::string h = header.str();
  // Total of magic (6) + version (2) + length (2) + header + '\n' is a multiple of 64.
  const size_t unpadded = 10 + h.size() + 1;
  h.append((64 - unpadded % 64) % 64, ' ');
  h.push_back('\n');
  const uint16_t header_len = static_cast<uint16_t>(h.size());
  const size_t bytes = static_cast<size_t>(Product(shape)) * ElementSize(type);
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(kMagic, 6);
    const char version[2] = {1, 0};
    out.write(version, 2);
    const char len[2] = {static_cast<char>(header_len & 0xff), static_cast<char>(header_len >> 8)};
    out.write(len, 2);
    out.write(h.data(), static_cast<std::streamsize>(h.size()));
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  });
}

// Value of `key` in the header dict: the text after "'key':" up to the matching end.
std::string DictValue(const std::string& header, const std::string& key, const std::string& name,
                      int64_t offset) {
  const std::string k = "'" + key + "'";
  size_t pos = header.find(k);
  if (pos == std::string::npos) throw FormatError(name, offset, "npy header lacks '" + key + "'");
  pos = header.find(':', pos + k.size());
  if (pos == std::string::npos) throw FormatError(name, offset, "npy header: no value for " + key);
  ++pos;
  while (pos < header.size() && header[pos] == ' ') ++pos;
  size_t end = pos;
  if (pos < header.size() && header[pos] == '(') {
    end = header.find(')', pos);
    if (end == std::string::npos) throw FormatError(name, offset, "npy header: unterminated shape");
    return header.substr(pos + 1, end - pos - 1);
  }
  if (pos < header.size() && header[pos] == '\'') {
    end = header.find('\'', pos + 1);
    if (end == std::string::npos)
      throw FormatError(name, offset, "npy header: unterminated string");
    return header.substr(pos + 1, end - pos - 1);
  }
  end = header.find_first_of(",}", pos);
  return header.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
}

}  // namespace

int64_t NpyArray::ElementCount() const { return Product(shape); }

std::vector<float> NpyArray::ToFloat(float integer_scale) const {
  const size_t n = static_cast<size_t>(ElementCount());
  std::vector<float> out(n);
  switch (type) {
    case NpyType::kFloat32:
      std::memcpy(out.data(), bytes.data(), n * 4);
      break;
    case NpyType::kInt8:
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<int8_t>(bytes[i]) * integer_scale;
      break;
    case NpyType::kUint8:
      for (size_t i = 0; i < n; ++i) out[i] = bytes[i] * integer_scale;
      break;
  }
  return out;
}

void WriteNpy(const std::string& path, const std::vector<int64_t>& shape, const float* data) {
  WriteNpyBytes(path, shape, NpyType::kFloat32, data);
}
void WriteNpy(const std::string& path, const std::vector<int64_t>& shape, const int8_t* data) {
  WriteNpyBytes(path, shape, NpyType::kInt8, data);
}
void WriteNpy(const std::string& path, const std::vector<int64_t>& shape, const uint8_t* data) {
  WriteNpyBytes(path, shape, NpyType::kUint8, data);
}

NpyArray ParseNpy(const std::vector<uint8_t>& b, const std::string& name) {
  if (b.size() < 10 || std::memcmp(b.data(), kMagic, 6) != 0) {
    throw FormatError(name, 0, "not a .npy file (bad magic string)");
  }
  const int major = b[6];
  size_t header_len = 0, header_start = 0;
  if (major == 1) {
    header_len = b[8] | (size_t{b[9]} << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (b.size() < 12) throw FormatError(name, 8, "truncated npy header length");
    header_len = b[8] | (size_t{b[9]} << 8) | (size_t{b[10]} << 16) | (size_t{b[11]} << 24);
    header_start = 12;
  } else {
    throw FormatError(name, 6, "unsupported npy format version " + std::to_string(major));
  }
  if (header_start + header_len > b.size()) {
    throw FormatError(name, static_cast<int64_t>(header_start), "truncated npy header");
  }
  const std::string header(reinterpret_cast<const char*>(b.data() + header_start), header_len);
  const int64_t off = static_cast<int64_t>(header_start);
  NpyArray a;
  const std::string descr = DictValue(header, "descr", name, off);
  if (descr == "<f4")
    a.type = NpyType::kFloat32;
  else if (descr == "|i1" || descr == "<i1" || descr == "i1")
    a.type = NpyType::kInt8;
  else if (descr == "|u1" || descr == "<u1" || descr == "u1")
    a.type = NpyType::kUint8;
  else
    throw FormatError(name, off, "unsupported npy dtype '" + descr + "' (float32, int8, uint8)");
  const std::string fortran = DictValue(header, "fortran_order", name, off);
  if (fortran.find("True") != std::string::npos) {
    throw FormatError(name, off, "Fortran-order npy arrays are not supported (save in C order)");
  }
  std::stringstream shape_text(DictValue(header, "shape", name, off));
  std::string item;
  while (std::getline(shape_text, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item.empty()) continue;
    char* end = nullptr;
    const long long v = std::strtoll(item.c_str(), &end, 10);
    if (*end != '\0' || v < 0 || v > (int64_t{1} << 40)) {
      throw FormatError(name, off, "bad npy shape entry '" + item + "'");
    }
    a.shape.push_back(v);
  }
  const size_t data_start = header_start + header_len;
  const long double expect = static_cast<long double>(a.ElementCount()) * ElementSize(a.type);
  if (expect != static_cast<long double>(b.size() - data_start)) {
    throw FormatError(name, static_cast<int64_t>(data_start),
                      "npy data size " + std::to_string(b.size() - data_start) +
                          " bytes disagrees with its shape (" +
                          std::to_string(static_cast<int64_t>(expect)) + " bytes expected)");
  }
  a.bytes.assign(b.begin() + static_cast<std::ptrdiff_t>(data_start), b.end());
  return a;
}

NpyArray ReadNpy(const std::string& path) { return ParseNpy(ReadFileBytes(path), path); }

}  // namespace hairgan
