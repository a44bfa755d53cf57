#include "merge/document.h"

#include <gtest/gtest.h>

namespace {

merge::Document sample() {
  merge::Document d;
  d.title = "row 7: Ada Lovelace";
  d.row = 7;
  d.line = 9;
  d.format = "envelope-c6";
  d.text = "Ada Lovelace\n12 St James's Square\nLondon";
  d.return_address = "C. Babbage";
  d.engine = "font";
  d.options.style = "writer=3";
  d.options.x_height_mm = 3;
  d.options.bias = 0.5;  // not the default, so a reader that drops it fails
  d.options.temperature = 0.5;
  d.options.seed = (uint64_t{1} << 53) - 1;
  return d;
}

std::string refusal(const nlohmann::json& j) {
  try {
    merge::document_from_json(j);
  } catch (const merge::DocumentError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << j.dump();
  return "";
}

TEST(Document, JsonRoundTripKeepsEveryField) {
  const merge::Document d = sample();
  const merge::Document back = merge::document_from_json(nlohmann::json::parse(to_json(d).dump()));
  EXPECT_EQ(back.title, d.title);
  EXPECT_EQ(back.row, d.row);
  EXPECT_EQ(back.line, d.line);
  EXPECT_EQ(back.format, d.format);
  EXPECT_EQ(back.text, d.text);
  EXPECT_EQ(back.return_address, d.return_address);
  EXPECT_EQ(back.engine, d.engine);
  EXPECT_EQ(back.options.style, d.options.style);
  EXPECT_DOUBLE_EQ(back.options.x_height_mm, 3);
  EXPECT_DOUBLE_EQ(back.options.bias, 0.5);
  EXPECT_DOUBLE_EQ(back.options.temperature, 0.5);
  EXPECT_EQ(back.options.seed, d.options.seed);
}

TEST(Document, TheJsonKeysAreTheDocumentedOnes) {
  // docs/merge.md documents these keys; a queue stores them, so renaming one breaks stored work.
  std::vector<std::string> keys;
  const nlohmann::json j = to_json(sample());
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"bias", "engine", "format", "line", "return_address",
                                            "row", "seed", "style", "temperature", "text", "title",
                                            "x_height_mm"}));
}

TEST(Document, OnlyFormatTextEngineAndSeedAreRequired) {
  const merge::Document d = merge::document_from_json(
      {{"format", "card-a6"}, {"text", "Dear Ada"}, {"engine", "font"}, {"seed", 5}});
  EXPECT_EQ(d.options.seed, 5u);
  EXPECT_DOUBLE_EQ(d.options.x_height_mm, synth::Options().x_height_mm);
  EXPECT_EQ(d.return_address, "");
}

TEST(Document, BadDocumentsAreRefusedNamingTheKey) {
  nlohmann::json good = to_json(sample());
  EXPECT_NE(refusal(nlohmann::json::array()).find("object"), std::string::npos);
  for (const char* key : {"format", "text", "engine", "seed"}) {
    nlohmann::json j = good;
    j.erase(key);
    EXPECT_NE(refusal(j).find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
  nlohmann::json j = good;
  j["format"] = "envelope-b4";
  EXPECT_NE(refusal(j).find("unknown format"), std::string::npos);
  j = good;
  j["seed"] = uint64_t{1} << 53;
  EXPECT_NE(refusal(j).find("\"seed\" must be at most"), std::string::npos);
  j["seed"] = -1;
  EXPECT_NE(refusal(j).find("\"seed\""), std::string::npos);
  j["seed"] = "7";
  EXPECT_NE(refusal(j).find("\"seed\""), std::string::npos);
  j = good;
  j["x_height_mm"] = 0;
  EXPECT_NE(refusal(j).find("\"x_height_mm\" must be between"), std::string::npos);
  j = good;
  j["text"] = " \n ";
  EXPECT_NE(refusal(j).find("empty"), std::string::npos);
  j = good;
  j["title"] = 3;
  EXPECT_NE(refusal(j).find("\"title\" must be a string"), std::string::npos);
}

TEST(Document, ADocumentsFileHasItsTagAndVersion) {
  const nlohmann::json file = merge::documents_to_json({sample(), sample()});
  EXPECT_EQ(file.at("penscript"), "documents");
  EXPECT_EQ(file.at("version"), merge::kDocumentVersion);
  EXPECT_EQ(merge::documents_from_json(file).size(), 2u);
  nlohmann::json wrong = file;
  wrong["version"] = 2;
  EXPECT_THROW(merge::documents_from_json(wrong), merge::DocumentError);
  EXPECT_THROW(merge::documents_from_json(nlohmann::json::object()), merge::DocumentError);
  wrong = file;
  wrong["documents"][1].erase("seed");
  try {
    merge::documents_from_json(wrong);
    FAIL();
  } catch (const merge::DocumentError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("document 2: ", 0), 0u) << e.what();
  }
}

}  // namespace
