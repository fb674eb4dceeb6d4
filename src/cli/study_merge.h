// mmsim study merge: the trials of one study, from one or more output folders (the shards'),
// into one table, trials.csv, and its summary, summary.csv. The table depends only on the
// trials' files, never on which process or host ran them, so the merge of N shards is byte
// for byte the table of a single-process run.
#pragma once

#include <string>
#include <vector>

namespace mm::cli {

struct MergeCounts {
  int trials = 0, ok = 0, failed = 0, missing = 0, torn = 0;
  std::string table_path, summary_path;
};

/// Merges the study folders in `dirs` (each a study folder, OUT/<study>, or an OUT holding
/// exactly one) into `out_dir`/<study>/ (empty: the first study folder). Every trial gets a
/// row: "ok", "FAILED", "torn" (metrics.csv does not match its manifest) or "missing" (no
/// folder or manifest: a shard that did not run, or was interrupted); the ones not ok are
/// listed on stderr. Prints the summary unless `quiet`. Throws UsageError for folders that
/// hold no study, or different studies.
MergeCounts MergeStudy(const std::vector<std::string>& dirs, const std::string& out_dir,
                       bool quiet);

}  // namespace mm::cli
