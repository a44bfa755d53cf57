// End to end: `penscript merge` on the example data in tests/data/merge makes one preview and one
// document per row, and a merge with bad rows names each of them and writes nothing at all.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "merge/document.h"

namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(PENSCRIPT_SOURCE_DIR) + "/tests/data/merge/";

struct Outcome {
  int code = -1;
  std::string err;
};

// penscript with `args`, its exit code and what it printed to stderr.
Outcome penscript(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(PENSCRIPT_BIN) + " " + args + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::ostringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("merge_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(MergeCli, TheExampleMakesAPreviewAndADocumentPerRow) {
  const fs::path dir = scratch("example");
  const Outcome r =
      penscript("merge --template " + kData + "address.txt --data " + kData +
                    "guests.csv --format envelope-c6 --return-address " + kData +
                    "sender.txt --engine font --seed 7 --svg " + (dir / "svg").string() +
                    " --json " + (dir / "docs.json").string(),
                dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* svg : {"row-1.svg", "row-2.svg", "row-3.svg"}) {
    EXPECT_GT(fs::file_size(dir / "svg" / svg), 1000u) << svg;
  }
  std::ifstream in(dir / "docs.json");
  const auto docs = merge::documents_from_json(nlohmann::json::parse(in));
  ASSERT_EQ(docs.size(), 3u);
  EXPECT_EQ(docs[1].title, "row 2: Alan Turing");
  EXPECT_EQ(docs[1].text, "Alan Turing\nHollymeade, Adlington Road\nWilmslow SK9 4LY");
  EXPECT_EQ(docs[2].text, "Grace Hopper\n1 Navy Yard\nBuilding 2\nArlington VA 22202");
  EXPECT_EQ(docs[0].return_address, "C. Babbage\n1 Dorset Street\nLondon W1U 4EG");
  EXPECT_NE(docs[0].options.seed, docs[1].options.seed);
}

TEST(MergeCli, ABadMergeNamesEveryBadRowAndWritesNothing) {
  const fs::path dir = scratch("bad");
  {
    std::ofstream csv(dir / "bad.csv");
    csv << "name,street,extra,city,postcode\nAda,1 St,,London,N1\n,2 St,,Paris,75001\n"
           "Alan,3 St,,,SK9\n";
  }
  const Outcome r =
      penscript("merge --template " + kData + "address.txt --data " + (dir / "bad.csv").string() +
                    " --format envelope-c6 --engine font --svg " + (dir / "svg").string() +
                    " --json " + (dir / "docs.json").string(),
                dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("2 problems; nothing was written"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 3, column 'name': empty"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 4, column 'city': empty"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "svg"));
  EXPECT_FALSE(fs::exists(dir / "docs.json"));
}

TEST(MergeCli, AnEnvelopeTheBedCannotTakeIsRefusedNamingBothSizes) {
  const fs::path dir = scratch("bed");
  const Outcome r = penscript("merge --template " + kData + "address.txt --data " + kData +
                                  "guests.csv --format envelope-dl --engine font --json " +
                                  (dir / "docs.json").string(),
                              dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("220 x 110 mm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "docs.json"));
}

}  // namespace
