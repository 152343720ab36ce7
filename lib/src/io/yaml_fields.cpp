#include "io/yaml_fields.hpp"

#include <algorithm>
#include <charconv>

#include <yaml-cpp/depthguard.h>

#include "io/yaml_checks.hpp"
#include "terramech/error.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace {

int mark_line(const YAML::Node& node) {
  const auto mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 1;
}

}  // namespace

YAML::Node load_yaml_text(std::string_view text, const std::string& origin) {
  const std::string contents(text);
  check_text(contents, origin);  // UTF-8 only, whatever the text came from
  check_single_document(contents, origin);
  YAML::Node root;
  try {
    root = YAML::Load(contents);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own limit (about 450 levels, reported as "bad file"): the message of ours.
    throw InputError(one_line(origin) + ":" +
                     std::to_string(e.mark.line >= 0 ? e.mark.line + 1 : 1) +
                     ": nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  } catch (const YAML::Exception& e) {
    throw InputError(one_line(origin) + ":" + std::to_string(e.mark.line + 1) +
                     ": not valid YAML: " + one_line(e.msg));
  }
  check_yaml_tree(root, origin);
  return root;
}

YAML::Node load_yaml_file(const std::filesystem::path& path) {
  return load_yaml_text(read_input_file(path), path.string());
}

std::string given(const YAML::Node& node) {
  if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

Fields::Fields(YAML::Node node, std::string origin, std::string prefix, UnknownKeys* unknown)
    : node_(std::move(node)),
      origin_(std::move(origin)),
      prefix_(std::move(prefix)),
      unknown_(unknown) {
  if (!node_.IsMap()) {
    const std::string what = prefix_.empty() ? std::string("the file") : prefix_;
    throw InputError(origin_ + ":" + std::to_string(mark_line(node_)) + ": " + what +
                     " must be a mapping of keys to values, got " + given(node_));
  }
}

std::string Fields::dotted(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

int Fields::line_of(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return mark_line(it->second);
  }
  return mark_line(node_);
}

void Fields::fail(const std::string& key, const std::string& message) const {
  throw InputError(origin_ + ":" + std::to_string(line_of(key)) + ": " + dotted(key) + ": " +
                   message);
}

void Fields::require(bool ok, const std::string& key, const std::string& allowed,
                     const std::string& given_value) const {
  if (!ok) fail(key, "must be " + allowed + ", got " + given_value);
}

bool Fields::has(const std::string& key) const {
  return node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node Fields::node(const std::string& key) {
  known_.push_back(key);
  return node_[key];
}

void Fields::missing(const std::string& key, const char* what) const {
  // A misspelt key is the likeliest cause: name it rather than the key it was meant to be
  // (but not a key already read as itself, as c1 is when c2 is missing).
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string present = it->first.IsScalar() ? it->first.Scalar() : std::string();
    const bool read = std::find(known_.begin(), known_.end(), present) != known_.end();
    if (present != key && !read && !nearest(present, {key}).empty()) {
      throw InputError(origin_ + ":" + std::to_string(mark_line(it->first)) + ": " +
                       dotted(present) + ": unknown key; did you mean \"" + dotted(key) + "\"?");
    }
  }
  throw InputError(origin_ + ":" + std::to_string(mark_line(node_)) + ": " + dotted(key) +
                   ": missing required " + what);
}

YAML::Node Fields::scalar(const std::string& key) {
  known_.push_back(key);
  YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) missing(key, "key");
  if (!value.IsScalar()) fail(key, "must be a single value, got " + given(value));
  return value;
}

std::string Fields::string(const std::string& key) {
  const std::string value = scalar(key).Scalar();
  if (value.empty()) fail(key, "must not be empty");
  return value;
}

std::optional<std::string> Fields::optional_string(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    return std::nullopt;
  }
  return string(key);
}

double Fields::quantity(const std::string& key, QuantityKind kind, std::optional<double> n) {
  const YAML::Node value = scalar(key);
  try {
    return parse_quantity(value.Scalar(), kind, BareNumber::rejected, n);
  } catch (const InputError& e) {
    fail(key, e.what());
  }
}

std::optional<double> Fields::optional_quantity(const std::string& key, QuantityKind kind,
                                                std::optional<double> n) {
  if (!has(key)) {
    known_.push_back(key);
    return std::nullopt;
  }
  return quantity(key, kind, n);
}

int Fields::integer(const std::string& key) {
  const std::string text = scalar(key).Scalar();
  int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || ptr != text.data() + text.size()) {
    fail(key, "must be a whole number, got \"" + text + "\"");
  }
  return value;
}

std::optional<int> Fields::optional_integer(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    return std::nullopt;
  }
  return integer(key);
}

Fields Fields::section(const std::string& key) {
  known_.push_back(key);
  const YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) missing(key, "section");
  if (!value.IsMap()) fail(key, "must be a mapping of keys to values, got " + given(value));
  return Fields(value, origin_, dotted(key), unknown_);
}

std::optional<Fields> Fields::optional_section(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    return std::nullopt;
  }
  return section(key);
}

void Fields::finish(const std::vector<std::string>& also_known) const {
  std::vector<std::string> all = known_;
  all.insert(all.end(), also_known.begin(), also_known.end());
  std::vector<std::string> unique;
  for (const auto& k : all) {
    if (std::find(unique.begin(), unique.end(), k) == unique.end()) unique.push_back(k);
  }
  all = unique;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (std::find(all.begin(), all.end(), key) != all.end()) continue;
    if (unknown_ != nullptr) {
      if (unknown_->mode == UnknownKeys::Mode::collect) {
        unknown_->found.push_back(dotted(key));
        continue;
      }
      if (unknown_->tolerated.count(dotted(key)) != 0) continue;
    }
    const std::string suggestion = nearest(key, all);
    std::string message =
        origin_ + ":" + std::to_string(mark_line(it->first)) + ": " + dotted(key) + ": unknown key";
    if (!suggestion.empty()) {
      message += "; did you mean \"" + dotted(suggestion) + "\"?";
    } else {
      std::string list;
      for (const auto& k : all)
        list += (list.empty() ? "" : ", ") + k;
      message += " (allowed here: " + list + ")";
    }
    throw InputError(message);
  }
}

}  // namespace terramech::detail
