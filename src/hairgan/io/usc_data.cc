#include "hairgan/io/usc_data.h"

#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/byte_io.h"
#include "hairgan/io/model_check.h"

namespace hairgan {

using io_internal::ByteReader;

HairModel ParseUscData(const std::vector<uint8_t>& bytes, const std::string& path) {
  ByteReader in(bytes, path);
  const int32_t n = in.Read<int32_t>("the strand count");
  if (n < 0) in.Fail(0, "negative strand count " + std::to_string(n));
  // Every strand takes at least its 4-byte point count.
  if (static_cast<uint64_t>(n) * 4 > in.remaining()) {
    in.Fail(0, "strand count " + std::to_string(n) + " needs at least " +
                   std::to_string(static_cast<uint64_t>(n) * 4) +
                   " more bytes but the file has only " + std::to_string(in.remaining()) +
                   " after it (truncated file or corrupt count)");
  }
  HairModel model;
  model.strands.resize(static_cast<size_t>(n));
  std::vector<float> xyz;
  for (int32_t s = 0; s < n; ++s) {
    const size_t at = in.offset();
    const int32_t m = in.Read<int32_t>("the point count of strand " + std::to_string(s));
    if (m < 0)
      in.Fail(at, "strand " + std::to_string(s) + ": negative point count " + std::to_string(m));
    // Room for these points and for the point counts of the strands still to come.
    const uint64_t need = static_cast<uint64_t>(m) * 12 + static_cast<uint64_t>(n - s - 1) * 4;
    if (need > in.remaining()) {
      in.Fail(at, "strand " + std::to_string(s) + ": point count " + std::to_string(m) + " needs " +
                      std::to_string(need) + " more bytes (with the counts of the " +
                      std::to_string(n - s - 1) + " strands after it) but only " +
                      std::to_string(in.remaining()) + " remain (truncated file or corrupt count)");
    }
    const size_t points_at = in.offset();
    xyz.resize(static_cast<size_t>(m) * 3);
    in.ReadArray(xyz.data(), xyz.size(), "points");
    const int64_t bad = io_internal::FirstNonFinite(xyz.data(), xyz.size());
    if (bad >= 0) {
      in.Fail(points_at + static_cast<size_t>(bad) * 4,
              "strand " + std::to_string(s) + " point " + std::to_string(bad / 3) +
                  ": coordinate " + "xyz"[bad % 3] + " is " +
                  io_internal::DescribeFloat(xyz[static_cast<size_t>(bad)]));
    }
    Strand& strand = model.strands[static_cast<size_t>(s)];
    strand.resize(static_cast<size_t>(m));
    for (int32_t i = 0; i < m; ++i) strand[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  }
  if (in.remaining() != 0) {
    in.Fail(in.offset(), std::to_string(in.remaining()) +
                             " unexpected bytes after the last strand " +
                             "(not a USC-HairSalon .data file, or a corrupt strand count)");
  }
  return model;
}

std::vector<uint8_t> SerializeUscData(const HairModel& model, const std::string& path) {
  io_internal::CheckModelForWriting(model, path, 0);
  const size_t int_max = static_cast<size_t>(std::numeric_limits<int32_t>::max());
  if (model.strands.size() > int_max) {
    throw InvalidArgument(path + ": " + std::to_string(model.strands.size()) +
                          " strands do not fit the int32 count of a .data file");
  }
  std::vector<uint8_t> out;
  out.reserve(4 + model.strands.size() * 4 + static_cast<size_t>(model.PointCount()) * 12);
  io_internal::Append(&out, static_cast<int32_t>(model.strands.size()));
  for (size_t s = 0; s < model.strands.size(); ++s) {
    const Strand& strand = model.strands[s];
    if (strand.size() > int_max / 3) {
      throw InvalidArgument(path + ": strand " + std::to_string(s) + " has too many points (" +
                            std::to_string(strand.size()) + ") for a .data file");
    }
    io_internal::Append(&out, static_cast<int32_t>(strand.size()));
    for (const Eigen::Vector3f& p : strand) io_internal::AppendArray(&out, p.data(), 3);
  }
  return out;
}

HairModel ReadUscDataFile(const std::string& path) {
  return ParseUscData(ReadFileBytes(path), path);
}

void WriteUscDataFile(const std::string& path, const HairModel& model) {
  const std::vector<uint8_t> bytes = SerializeUscData(model, path);
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace hairgan
