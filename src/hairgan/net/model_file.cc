#include "hairgan/net/model_file.h"

#include <set>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"

namespace hairgan::net {
namespace {

constexpr const char* kFormat = "hairgan-generator";
constexpr int64_t kVersion = 1;

using GenericDict = c10::Dict<c10::IValue, c10::IValue>;

const c10::IValue& Field(const GenericDict& dict, const std::string& key, const std::string& path) {
  auto it = dict.find(c10::IValue(key));
  if (it == dict.end()) throw FormatError(path, -1, "no field '" + key + "'");
  return it->value();
}

}  // namespace

void SaveGenerator(const std::string& path, const Generator& generator,
                   const nlohmann::json& meta) {
  CheckArgument(meta.is_object(), "SaveGenerator: meta must be a JSON object");
  c10::Dict<std::string, torch::Tensor> state;
  torch::NoGradGuard no_grad;
  for (const auto& item : generator->named_parameters())
    state.insert(item.key(), item.value().detach().to(torch::kCPU, torch::kFloat).contiguous());
  for (const auto& item : generator->named_buffers())
    state.insert(item.key(), item.value().detach().to(torch::kCPU).contiguous());
  c10::impl::GenericDict file(c10::StringType::get(), c10::AnyType::get());
  file.insert(std::string("format"), std::string(kFormat));
  file.insert(std::string("version"), kVersion);
  file.insert(std::string("preset"), generator->preset.name);
  file.insert(std::string("state_dict"), state);
  file.insert(std::string("meta"), meta.dump());
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(file));
  AtomicWrite(path, [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); });
}

LoadedGenerator LoadGenerator(const std::string& path) {
  const std::vector<uint8_t> raw = ReadFileBytes(path);
  c10::IValue value;
  try {
    value = torch::pickle_load(std::vector<char>(raw.begin(), raw.end()));
  } catch (const c10::Error& e) {
    throw FormatError(path, -1,
                      std::string("not a torch pickle file: ") + e.what_without_backtrace());
  }
  if (!value.isGenericDict()) throw FormatError(path, -1, "not a dictionary");
  const GenericDict dict = value.toGenericDict();
  const c10::IValue& format = Field(dict, "format", path);
  if (!format.isString() || format.toStringRef() != kFormat)
    throw FormatError(path, -1, "not a hairgan generator file (field 'format')");
  const c10::IValue& version = Field(dict, "version", path);
  if (!version.isInt() || version.toInt() != kVersion)
    throw FormatError(path, -1, "unsupported version (field 'version'; this build reads 1)");
  const c10::IValue& preset_name = Field(dict, "preset", path);
  if (!preset_name.isString()) throw FormatError(path, -1, "field 'preset' is not a string");
  LoadedGenerator loaded;
  try {
    loaded.preset = GetPreset(preset_name.toStringRef());
  } catch (const InvalidArgument& e) {
    throw FormatError(path, -1, e.what());
  }
  const c10::IValue& meta = Field(dict, "meta", path);
  if (!meta.isString()) throw FormatError(path, -1, "field 'meta' is not a string");
  try {
    loaded.meta = nlohmann::json::parse(meta.toStringRef());
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path, -1, std::string("field 'meta' is not JSON: ") + e.what());
  }
  const c10::IValue& state_value = Field(dict, "state_dict", path);
  if (!state_value.isGenericDict()) throw FormatError(path, -1, "field 'state_dict' is not a dict");
  const GenericDict state = state_value.toGenericDict();

  loaded.generator = Generator(loaded.preset);
  torch::NoGradGuard no_grad;
  std::set<std::string> expected;
  auto assign = [&](const std::string& name, torch::Tensor& target) {
    expected.insert(name);
    auto it = state.find(c10::IValue(name));
    if (it == state.end() || !it->value().isTensor())
      throw FormatError(path, -1, "state_dict lacks tensor '" + name + "'");
    const torch::Tensor& t = it->value().toTensor();
    if (t.sizes() != target.sizes()) {
      std::ostringstream msg;
      msg << "tensor '" << name << "' has shape " << t.sizes() << ", preset '" << loaded.preset.name
          << "' needs " << target.sizes();
      throw FormatError(path, -1, msg.str());
    }
    target.copy_(t);
  };
  for (auto& item : loaded.generator->named_parameters()) assign(item.key(), item.value());
  for (auto& item : loaded.generator->named_buffers()) assign(item.key(), item.value());
  for (const auto& entry : state) {
    if (!entry.key().isString() || !expected.count(entry.key().toStringRef()))
      throw FormatError(path, -1,
                        "state_dict has an unexpected entry '" +
                            (entry.key().isString() ? entry.key().toStringRef() : "?") + "'");
  }
  loaded.generator->eval();
  return loaded;
}

}  // namespace hairgan::net
