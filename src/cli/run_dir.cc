#include "run_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "mm/scenario/output/csv.h"

namespace mm::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<int> g_next_dir{0};  // the <n> of .<name>.tmp-<pid>-<n>: unique within a process

[[noreturn]] void ThrowFs(const std::string& what, const std::error_code& ec) {
  throw std::runtime_error(what + ": " + ec.message());
}

// A hidden sibling of `name` that a process killed before its end left behind
// (".<name>.tmp-<pid>-<n>" or ".<name>.old-<pid>-<n>" of a pid no longer running).
bool IsStale(const std::string& entry, const std::string& name) {
  for (const char* kind : {".tmp-", ".old-"}) {
    const std::string prefix = "." + name + kind;
    if (entry.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(entry.c_str() + prefix.size(), &end, 10);
    if (end == nullptr || *end != '-' || pid <= 0 || pid == static_cast<long>(::getpid())) {
      return false;
    }
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  }
  return false;
}

void RemoveStale(const fs::path& root, const std::string& name) {
  std::error_code ec;
  for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    if (IsStale(it->path().filename().string(), name)) {
      std::error_code rm_ec;
      fs::remove_all(it->path(), rm_ec);  // best effort: it is hidden and harmless
    }
  }
}

std::string Sibling(const fs::path& root, const std::string& name, const char* kind) {
  return (root /
          ("." + name + kind + std::to_string(::getpid()) + "-" + std::to_string(g_next_dir++)))
      .string();
}

// Puts `from` at `to`, replacing a folder there. The crash windows, and why they are safe:
// Linux swaps the two atomically (renameat2 RENAME_EXCHANGE), so `to` is at every instant
// either the old complete run or the new one; a crash after the swap leaves the old run in the
// hidden `from`, removed by the next run of this name. Where the file system cannot swap, the
// old folder is first renamed aside (.<name>.old-<pid>-<n>): a crash between the two renames
// leaves `to` absent but both runs whole under hidden names, never one folder mixing them.
void ReplaceDir(const fs::path& from, const fs::path& to) {
#ifdef RENAME_EXCHANGE  // glibc >= 2.28 on Linux >= 3.15
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
    std::error_code ec;
    fs::remove_all(from, ec);
    if (ec) ThrowFs("cannot remove the earlier run's folder (now " + from.string() + ")", ec);
    return;
  }
  const int swap_errno = errno;
#else
  const int swap_errno = ENOSYS;
#endif
  if (swap_errno != ENOENT && swap_errno != EINVAL && swap_errno != ENOSYS) {
    throw std::runtime_error("cannot move '" + from.string() + "' to '" + to.string() +
                             "': " + std::strerror(swap_errno));
  }
  std::error_code ec;
  std::string aside;
  if (fs::exists(to, ec)) {  // EINVAL, ENOSYS: this file system cannot swap
    aside = Sibling(to.parent_path(), to.filename().string(), ".old-");
    fs::rename(to, aside, ec);
    if (ec) ThrowFs("cannot move the earlier run's folder '" + to.string() + "' aside", ec);
  }
  fs::rename(from, to, ec);
  if (ec) ThrowFs("cannot move '" + from.string() + "' to '" + to.string() + "'", ec);
  if (!aside.empty()) {
    fs::remove_all(aside, ec);
    if (ec) ThrowFs("cannot remove the earlier run's folder (now " + aside + ")", ec);
  }
}

}  // namespace

RunDir::RunDir(const std::string& out_root, const scenario::Scenario& s) {
  const fs::path root(out_root);
  final_ = (root / s.name).string();
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) ThrowFs("cannot create output folder '" + root.string() + "'", ec);
  RemoveStale(root, s.name);
  had_previous_ = fs::exists(final_, ec);
  temp_ = Sibling(root, s.name, ".tmp-");
  fs::create_directory(temp_, ec);
  if (ec) ThrowFs("cannot create output folder '" + temp_ + "'", ec);
  // The exact input of the run, first: even a failing run keeps it (CommitFailed).
  scenario::WriteFileAtomically((fs::path(temp_) / "scenario.yaml").string(), scenario::ToYaml(s));
}

RunDir::~RunDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void RunDir::Commit() {
  ReplaceDir(temp_, final_);
  committed_ = true;
}

void RunDir::CommitFailed(const std::string& error) {
  std::error_code ec;
  for (fs::directory_iterator it(temp_, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename() != "scenario.yaml") {
      std::error_code rm_ec;
      fs::remove_all(it->path(), rm_ec);
    }
  }
  scenario::WriteFileAtomically((fs::path(temp_) / "error.txt").string(),
                                "This run failed; its outputs were not written.\n" + error +
                                    "\nRepeat it with: mmsim run " +
                                    (fs::path(final_) / "scenario.yaml").string() + "\n");
  Commit();
}

}  // namespace mm::cli
