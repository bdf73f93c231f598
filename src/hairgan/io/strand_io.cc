#include "hairgan/io/strand_io.h"

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/usc_data.h"

namespace hairgan {

namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s;
}

std::string DescribeExtension(const std::string& ext) {
  return ext.empty() ? "no extension" : "extension \"" + ext + "\"";
}

}  // namespace

std::vector<std::string> ReadableStrandExtensions() { return {".data", ".hair"}; }

std::vector<std::string> WritableStrandExtensions() {
  return {".data", ".hair", ".usda", ".ply", ".obj"};
}

HairModel ReadHairModel(const std::string& path, const StrandReadOptions& options) {
  RefuseFolder(path);  // before the extension, which a folder usually lacks
  const std::string ext = FileExtension(path);
  if (ext == ".data") return ReadUscDataFile(path);
  if (ext == ".hair") return ReadHairFile(path, options.hair);
  std::string why = ext == ".usda" || ext == ".ply" || ext == ".obj"
                        ? " (hairgan writes it but does not read it)"
                        : "";
  throw InvalidArgument(path + ": cannot read strands from a file with " + DescribeExtension(ext) +
                        why + "; readable strand formats: " + Join(ReadableStrandExtensions()));
}

void WriteHairModel(const std::string& path, const HairModel& model,
                    const StrandWriteOptions& options) {
  const std::string ext = FileExtension(path);
  if (ext == ".data") return WriteUscDataFile(path, model);
  if (ext == ".hair") return WriteHairFile(path, model);
  if (ext == ".usda") return WriteUsda(path, model, options.usda);
  if (ext == ".ply") return WritePly(path, model, options.ply);
  if (ext == ".obj") return WriteObj(path, model, options.obj);
  throw InvalidArgument(path + ": cannot write strands to a file with " + DescribeExtension(ext) +
                        "; writable strand formats: " + Join(WritableStrandExtensions()));
}

}  // namespace hairgan
