// The network's training in its own executable (issue 22): `penscript` does not link libtorch, so
// every command starts without its 289 shared libraries, and `penscript train` and `penscript
// adapt` still work, through penscript-torch. Structural facts only; how fast penscript starts is
// `penscript bench startup` (docs/benchmarks.md).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;     // the exit status, -1 if it did not exit
  std::string output;  // standard output and error
};

Outcome run(const std::string& command) {
  Outcome r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) r.output.append(buffer, n);
  const int status = ::pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `text` as one word for sh.
std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The DT_NEEDED entries of an ELF file, by readelf.
std::vector<std::string> needed(const std::string& file) {
  const Outcome r = run("readelf -d '" + file + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  std::vector<std::string> libs;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("(NEEDED)") == std::string::npos) continue;
    const size_t open = line.find('['), close = line.find(']');
    if (open != std::string::npos && close > open)
      libs.push_back(line.substr(open + 1, close - open - 1));
  }
  return libs;
}

bool is_torch(const std::string& lib) {
  return lib.rfind("libtorch", 0) == 0 || lib.rfind("libc10", 0) == 0;
}

TEST(TorchHelper, PenscriptDoesNotLinkLibtorchAndTheHelperDoes) {
  const std::vector<std::string> direct = needed(PENSCRIPT_BIN);
  ASSERT_FALSE(direct.empty()) << "readelf found no NEEDED entries in " << PENSCRIPT_BIN;
  for (const std::string& lib : direct) EXPECT_FALSE(is_torch(lib)) << lib;
  // Nor through another library: everything the loader would map.
  const Outcome ldd = run("ldd '" PENSCRIPT_BIN "'");
  ASSERT_EQ(ldd.status, 0) << ldd.output;
  EXPECT_EQ(ldd.output.find("libtorch"), std::string::npos) << ldd.output;
  EXPECT_EQ(ldd.output.find("libc10"), std::string::npos) << ldd.output;
  // The same check finds libtorch where it is, so the two above can fail.
  bool helper_has_torch = false;
  for (const std::string& lib : needed(PENSCRIPT_TORCH_BIN)) helper_has_torch |= is_torch(lib);
  EXPECT_TRUE(helper_has_torch) << PENSCRIPT_TORCH_BIN << " does not link libtorch";
}

TEST(TorchHelper, TrainAndAdaptHelpAreTheHelpers) {
  const Outcome train = run("'" PENSCRIPT_BIN "' train --help");
  EXPECT_EQ(train.status, 0) << train.output;
  EXPECT_NE(train.output.find("--corpus"), std::string::npos) << train.output;
  EXPECT_NE(train.output.find("--resume"), std::string::npos) << train.output;
  const Outcome adapt = run("'" PENSCRIPT_BIN "' adapt --help");
  EXPECT_EQ(adapt.status, 0) << adapt.output;
  EXPECT_NE(adapt.output.find("--samples"), std::string::npos) << adapt.output;
  // Listed where a person looks for them.
  const Outcome help = run("'" PENSCRIPT_BIN "' --help");
  EXPECT_EQ(help.status, 0) << help.output;
  for (const char* name : {"train", "adapt", "write", "vm", "synth"})
    EXPECT_NE(help.output.find(std::string("  ") + name), std::string::npos) << name;
}

TEST(TorchHelper, AMissingHelperIsNamed) {
  const Outcome r = run("PENSCRIPT_TORCH_HELPER=/nonexistent/penscript-torch '" PENSCRIPT_BIN
                        "' train --corpus x -o y");
  EXPECT_EQ(r.status, 127) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/penscript-torch"), std::string::npos) << r.output;
}

// corpus -> train -> adapt on a tiny network, every step through `penscript`.
TEST(TorchHelper, TrainThenAdaptThroughPenscript) {
  const fs::path dir =
      fs::temp_directory_path() / ("penscript-torch-helper-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "samples");
  const std::string bin = std::string("'") + PENSCRIPT_BIN + "'";
  const std::string d = dir.string();
  const Outcome corpus =
      run(bin + " corpus -q -o " + d + "/corpus --lines 40 --writers 8 --seed 3");
  ASSERT_EQ(corpus.status, 0) << corpus.output;
  const Outcome train = run(bin + " train --corpus " + d + "/corpus -o " + d +
                            "/m.psrnn --steps 3 --batch 2 --hidden 8 --layers 1 --window 2 "
                            "--mixtures 2 --validate-every 3 --valid-lines 2 --max-lines 16");
  ASSERT_EQ(train.status, 0) << train.output;
  EXPECT_NE(train.output.find("trained to step 3"), std::string::npos) << train.output;
  ASSERT_TRUE(fs::exists(dir / "m.psrnn"));
  ASSERT_TRUE(fs::exists(dir / "m.psrnn.ckpt"));

  // Three short texts of the corpus (so the network knows their characters), in the stroke font.
  std::ifstream lines(dir / "corpus" / "train.jsonl");
  int written = 0;
  for (std::string line; written < 3 && std::getline(lines, line);) {
    const std::string text = nlohmann::json::parse(line).at("text").get<std::string>();
    if (text.size() > 30 || text[0] == '-') continue;
    const Outcome synth = run(bin + " synth --engine font " + quoted(text) + " -o " + d +
                              "/samples/" + std::to_string(written++) + ".json");
    ASSERT_EQ(synth.status, 0) << synth.output;
  }
  ASSERT_EQ(written, 3) << "the corpus has too few short lines";
  const Outcome adapt =
      run(bin + " adapt --style tiny --samples " + d + "/samples --model " + d + "/m.psrnn -o " +
          d + "/tiny.psstyle --steps 2 --rehearsal 0 --threads 1");
  ASSERT_EQ(adapt.status, 0) << adapt.output;
  EXPECT_NE(adapt.output.find("wrote " + d + "/tiny.psstyle"), std::string::npos) << adapt.output;
  EXPECT_TRUE(fs::exists(dir / "tiny.psstyle"));
  fs::remove_all(dir);
}

}  // namespace
