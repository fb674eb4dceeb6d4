#include "job.h"

#include <cstdio>

namespace mm::cli {

const char* StateName(JobState s) {
  switch (s) {
    case JobState::kPending:
      return "not started";
    case JobState::kRunning:
      return "running";
    case JobState::kOk:
      return "ok";
    case JobState::kBadFile:
      return "bad file";
    case JobState::kFailed:
      return "FAILED";
    case JobState::kInterrupted:
      return "interrupted";
  }
  return "?";
}

bool Finished(const Job& job) {
  return job.state != JobState::kInterrupted && job.state != JobState::kPending &&
         job.state != JobState::kRunning;
}

std::unique_ptr<Job> LoadJob(const std::string& file, const std::vector<std::string>& overrides,
                             const std::string& out_root,
                             std::map<std::string, std::string>* name_to_file) {
  auto job = std::make_unique<Job>();
  job->file = file;
  job->out_root = out_root;
  try {
    job->scenario = scenario::LoadScenarioFile(file, overrides);
    const auto [it, inserted] = name_to_file->emplace(out_root + "/" + job->scenario->name, file);
    if (!inserted) {
      throw scenario::ScenarioError(file + ": name: '" + job->scenario->name +
                                        "' is also the name of " + it->second +
                                        " (each run needs its own output folder)",
                                    file, 0, 0, "name");
    }
  } catch (const scenario::ScenarioError& e) {
    job->error = e.what();
    job->state = JobState::kBadFile;
    std::fprintf(stderr, "%s\n", e.what());
  }
  return job;
}

}  // namespace mm::cli
