#include "yaml_checks.hpp"

#include <algorithm>
#include <vector>

#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace {

std::string line_of(const YAML::Node& node) {
  const auto mark = node.Mark();
  return std::to_string(mark.line >= 0 ? mark.line + 1 : 1);
}

class Walker {
 public:
  explicit Walker(const std::string& origin) : origin_(origin) {}

  void walk(const YAML::Node& node) {
    if (++nodes_ > kMaxYamlNodes) {
      fail(node, "the document expands to more than " + std::to_string(kMaxYamlNodes) +
                     " values (aliases used too often)");
    }
    if (!node.IsMap() && !node.IsSequence()) return;
    if (static_cast<int>(path_.size()) >= kMaxYamlDepth) {
      fail(node, "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    }
    if (std::any_of(path_.begin(), path_.end(), [&](const YAML::Node& n) { return n.is(node); })) {
      fail(node, "an alias refers to a mapping or list that contains it");
    }
    path_.push_back(node);
    if (node.IsMap()) {
      std::vector<std::pair<std::string, YAML::Node>> keys;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar()) {
          const std::string key = it->first.Scalar();
          for (const auto& [k, first] : keys) {
            if (k == key) {
              fail(it->first, "key \"" + one_line(key) + "\" is given twice (first on line " +
                                  line_of(first) + "); give each key once");
            }
          }
          keys.emplace_back(key, it->first);
        } else {
          walk(it->first);
        }
        walk(it->second);
      }
    } else {
      for (const auto& item : node)
        walk(item);
    }
    path_.pop_back();
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(one_line(origin_) + ":" + line_of(node) + ": " + message);
  }
  const std::string& origin_;
  std::vector<YAML::Node> path_;
  long nodes_ = 0;
};

}  // namespace

void check_yaml_tree(const YAML::Node& root, const std::string& origin) {
  Walker(origin).walk(root);
}

}  // namespace terramech::detail
