// A topic of the wrong type would only show as a roscpp log line ("wants topic ... to have
// datatype/md5sum ...") and a node that waits forever: the nodes check the master's list of
// advertised topics instead and stop with what was expected and what was found.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mm::ros {

class TopicTypeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// (resolved topic name, the message type this node takes on it).
using TopicTypes = std::vector<std::pair<std::string, std::string>>;

/// Throws TopicTypeError naming the topic, its type on the master and the expected type when
/// any of `expected` is advertised with another type; topics not advertised yet pass.
/// `node` names the caller in the message ("mmsim ros sim").
void CheckTopicTypes(const TopicTypes& expected, const std::string& node);

/// How many nodes the master lists as subscribers of `topic` (resolved name); 0 when the
/// master does not answer.
int MasterSubscriberCount(const std::string& topic);

}  // namespace mm::ros
