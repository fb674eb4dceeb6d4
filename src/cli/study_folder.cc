#include "study_folder.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "exit_codes.h"
#include "mm/scenario/output/csv.h"
#include "study_manifest.h"

namespace mm::cli {

namespace fs = std::filesystem;

std::string StudyDir(const std::string& out_dir, const scenario::Study& study) {
  return (fs::path(out_dir) / study.name).string();
}

std::string TrialsDir(const std::string& study_dir) {
  return (fs::path(study_dir) / "trials").string();
}

std::string StudyRecord(const scenario::Study& study) {
  // The file and the overrides decide every trial (with the base scenario, whose effect each
  // trial's scenario_hash records).
  std::string identity = ReadFileText(study.source);
  for (const std::string& o : study.overrides) identity += "\n--set " + o;
  std::ostringstream o;
  o << "{\n  \"study\": " << JsonString(study.name) << ",\n  \"trials\": " << study.trials
    << ",\n  \"seed\": " << study.seed << ",\n  \"study_hash\": " << JsonString(Fnv1a64Hex(identity))
    << ",\n  \"pass\": {";
  for (std::size_t i = 0; i < study.predicates.size(); ++i) {
    o << (i ? ", " : "") << JsonString(study.predicates[i].name) << ": "
      << JsonString(study.predicates[i].text);
  }
  o << "},\n  \"metrics\": [";
  for (std::size_t i = 0; i < study.metrics.size(); ++i) {
    o << (i ? ", " : "") << JsonString(study.metrics[i]);
  }
  o << "]\n}\n";
  return o.str();
}

void ClaimStudyDir(const std::string& study_dir, const std::string& record) {
  std::error_code ec;
  fs::create_directories(TrialsDir(study_dir), ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder '" + study_dir + "': " + ec.message());
  }
  const std::string path = (fs::path(study_dir) / "study.json").string();
  if (fs::exists(path)) {
    if (ReadFileText(path) == record) return;
    throw UsageError(study_dir +
                     " holds the trials of another study (its study.json differs: another file, "
                     "seed, trial count or --set); choose another --out");
  }
  // Array tasks start together: each writes its own temporary file (the same text) and renames
  // it into place, so no task can see a half-written study.json or lose a rename race.
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary);
    out << record;
    if (!out.flush()) {
      fs::remove(temp, ec);
      throw std::runtime_error("cannot write '" + temp + "'");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error("cannot rename '" + temp + "' to '" + path + "'");
  }
  if (ReadFileText(path) != record) {  // another study claimed it at the same moment
    throw UsageError(study_dir + " holds the trials of another study; choose another --out");
  }
}

}  // namespace mm::cli
