#include "io/yaml_checks.hpp"

#include <algorithm>
#include <string_view>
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

void check_single_document(const std::string& text, const std::string& origin) {
  auto marker = [](std::string_view line, std::string_view m) {
    return line.substr(0, 3) == m &&
           (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
  };
  bool content = false;  // a node of the first document was seen
  bool ended = false;    // after a `...` line
  int number = 0;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line(text.data() + start, end - start);
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    const bool blank = first == std::string_view::npos || line[first] == '#';
    const bool directive = !content && !line.empty() && line[0] == '%';
    if (marker(line, "---")) {
      if (content || ended) {
        throw InputError(one_line(origin) + ":" + std::to_string(number) +
                         ": a second YAML document; a file holds exactly one");
      }
      const auto rest = line.find_first_not_of(" \t\r", 3);
      content = rest != std::string_view::npos && line[rest] != '#';
    } else if (marker(line, "...")) {
      ended = content || ended;
    } else if (!blank && !directive) {
      if (ended) {
        throw InputError(one_line(origin) + ":" + std::to_string(number) +
                         ": a second YAML document; a file holds exactly one");
      }
      content = true;
    }
    start = end + 1;
  }
}

void check_yaml_tree(const YAML::Node& root, const std::string& origin) {
  Walker(origin).walk(root);
}

}  // namespace terramech::detail
