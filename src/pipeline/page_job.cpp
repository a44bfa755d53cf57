#include "pipeline/page_job.h"

#include "machine/job_time.h"
#include "machine/transform.h"

namespace pipeline {

std::vector<PageJob> plan_jobs(std::vector<ink::Ink> pages, const machine::Profile& profile) {
  const machine::Transform transform(profile);
  std::vector<PageJob> jobs;
  for (size_t i = 0; i < pages.size(); ++i) {
    PageJob pj;
    pj.page = pj.journal_page = i;
    pj.intended = std::move(pages[i]);
    try {
      pj.job = transform.build_job(pj.intended);
    } catch (const machine::BoundsError& e) {
      throw PageBoundsError(i, e.what());
    }
    pj.estimate_s = machine::job_time_s(pj.job, profile);
    jobs.push_back(std::move(pj));
  }
  return jobs;
}

}  // namespace pipeline
