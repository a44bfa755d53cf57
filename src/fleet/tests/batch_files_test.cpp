#include "fleet/batch_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace fleet {
namespace {

using ::testing::HasSubstr;

TEST(BatchFiles, TextBecomesOneDocumentWithDefaultOptions) {
  const NewJob j = job_from_text("/letters/ada.txt", "Dear Ada,\n\"thanks\"\n");
  EXPECT_EQ(j.title, "ada.txt");
  EXPECT_EQ(nlohmann::json::parse(j.document),
            (nlohmann::json{{"text", "Dear Ada,\n\"thanks\"\n"}}));
  EXPECT_GE(j.seed, 0);
  EXPECT_THROW(job_from_text("empty.txt", " \n"), QueueError);
  EXPECT_THROW(job_from_text("latin1.txt", "caf\xe9"), QueueError);
}

TEST(BatchFiles, DocumentsKeepTheirFieldsTitleAndSeed) {
  const std::vector<NewJob> jobs = jobs_from_documents(
      "docs.json",
      R"([{"title":"to Ada","text":"Hi","seed":42,"page":{"size":"A4"}},{"text":"Ho"}])");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].title, "to Ada");
  EXPECT_EQ(jobs[0].seed, 42);
  EXPECT_EQ(nlohmann::json::parse(jobs[0].document)["page"]["size"], "A4");
  EXPECT_EQ(jobs[1].title, "docs.json document 2");
}

TEST(BatchFiles, MergeDocumentsFileIsRead) {
  const std::vector<NewJob> jobs = jobs_from_documents(
      "merge.json",
      R"({"penscript":"documents","version":1,"documents":[{"title":"row 1","text":"Ada","seed":9}]})");
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].title, "row 1");
  EXPECT_EQ(jobs[0].seed, 9);
}

TEST(BatchFiles, BadDocumentsFileSaysWhy) {
  auto refusal = [](const std::string& text) {
    try {
      jobs_from_documents("docs.json", text);
    } catch (const QueueError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(refusal("{\"text\":\"Hi\"}"), HasSubstr("JSON array"));
  EXPECT_THAT(refusal("[{\"text\":\"Hi\"}, 3]"), HasSubstr("document 2 is not a JSON object"));
  EXPECT_THAT(refusal("[]"), HasSubstr("no documents"));
  EXPECT_THAT(refusal("[{"), HasSubstr("not valid JSON"));
  EXPECT_THROW(jobs_from_text_file("/nonexistent/letter.txt"), QueueError);
}

}  // namespace
}  // namespace fleet
