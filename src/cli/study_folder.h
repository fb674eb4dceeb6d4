// A study's output folder, OUT/<study>/:
//   study.json            what every shard ran (the study's name, trials, seed, predicates,
//                         metrics and the hash of its file and overrides): shards must agree
//   trials/<study>_<iiiii>/   one folder per trial (run_dir.h): scenario.yaml, metrics.csv,
//                         manifest.json (study_manifest.h)
//   trials.csv, summary.csv   written by a whole-study run and by `mmsim study merge`
#pragma once

#include <string>

#include "mm/scenario/study/study.h"

namespace mm::cli {

/// OUT/<study>.
std::string StudyDir(const std::string& out_dir, const scenario::Study& study);
/// OUT/<study>/trials.
std::string TrialsDir(const std::string& study_dir);

/// study.json's text for `study` (deterministic: shards compare it byte for byte).
std::string StudyRecord(const scenario::Study& study);

/// Writes study.json into `study_dir` (created), or fails with a UsageError naming the folder
/// when it already holds a different study: two studies must not share a folder.
void ClaimStudyDir(const std::string& study_dir, const std::string& record);

}  // namespace mm::cli
