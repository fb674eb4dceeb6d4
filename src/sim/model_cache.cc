#include "model_cache.h"

#include <deque>
#include <memory>
#include <mutex>
#include <utility>

namespace mm::sim::detail {
namespace {

struct Entry {
  std::string key;
  std::shared_ptr<mjModel> model;
};

// A handful: a suite or study alternates between few models, and each is ~1 MB.
constexpr std::size_t kMaxEntries = 4;

std::mutex& CacheMutex() {
  static std::mutex m;
  return m;
}
std::deque<Entry>& Cache() {
  static std::deque<Entry> c;  // most recent first
  return c;
}

}  // namespace

mjModel* CachedModelCopy(const std::string& path, const std::string& xml,
                         const std::function<mjModel*()>& compile) {
  const std::string key = path + '\0' + xml;
  std::shared_ptr<mjModel> hit;
  {
    std::lock_guard<std::mutex> lock(CacheMutex());
    for (auto it = Cache().begin(); it != Cache().end(); ++it) {
      if (it->key != key) continue;
      hit = it->model;
      Entry e = std::move(*it);
      Cache().erase(it);
      Cache().push_front(std::move(e));
      break;
    }
  }
  // The copy is made outside the lock: another thread holding the shared_ptr keeps it alive.
  if (hit) return mj_copyModel(nullptr, hit.get());
  mjModel* fresh = compile();  // throws on a bad model: nothing is cached
  std::shared_ptr<mjModel> kept(mj_copyModel(nullptr, fresh), mj_deleteModel);
  if (kept) {
    std::lock_guard<std::mutex> lock(CacheMutex());
    Cache().push_front({key, std::move(kept)});
    if (Cache().size() > kMaxEntries) Cache().pop_back();
  }
  return fresh;
}

}  // namespace mm::sim::detail
