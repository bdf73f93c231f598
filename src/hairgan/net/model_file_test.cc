#include "hairgan/net/model_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan::net {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/hairgan_net_" + std::to_string(getpid()) + "_" + name;
}

TEST(ModelFile, RoundTripGivesIdenticalOutputs) {
  at::set_num_threads(ThreadCount());
  torch::manual_seed(11);
  Generator g(GetPreset("tiny"));
  const std::string path = TempPath("g.pt");
  SaveGenerator(path, g, {{"step", 1234}, {"note", "unit test"}});
  LoadedGenerator loaded = LoadGenerator(path);
  EXPECT_EQ(loaded.preset.name, "tiny");
  EXPECT_EQ(loaded.meta["step"], 1234);
  EXPECT_EQ(loaded.meta["note"], "unit test");
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::rand({2, 4, 128, 128});
  EXPECT_TRUE(torch::equal(g->forward(x), loaded.generator->forward(x)));
  // Parameters are equal one by one (same names).
  auto a = g->named_parameters();
  auto b = loaded.generator->named_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (const auto& item : a) EXPECT_TRUE(torch::equal(item.value(), b[item.key()])) << item.key();
  std::remove(path.c_str());
}

TEST(ModelFile, Errors) {
  EXPECT_THROW(LoadGenerator(TempPath("missing.pt")), IoError);
  const std::string junk = TempPath("junk.pt");
  { std::ofstream(junk) << "not a model"; }
  EXPECT_THROW(LoadGenerator(junk), FormatError);
  // A valid pickle of something else.
  const std::string other = TempPath("other.pt");
  {
    c10::impl::GenericDict d(c10::StringType::get(), c10::AnyType::get());
    d.insert(std::string("format"), std::string("something-else"));
    const auto bytes = torch::pickle_save(c10::IValue(d));
    std::ofstream(other, std::ios::binary).write(bytes.data(), bytes.size());
  }
  try {
    LoadGenerator(other);
    ADD_FAILURE() << "no throw";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("format"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SaveGenerator(TempPath("bad.pt"), Generator(GetPreset("tiny")), nlohmann::json(3)),
               InvalidArgument);
  std::remove(junk.c_str());
  std::remove(other.c_str());
}

}  // namespace
}  // namespace hairgan::net
