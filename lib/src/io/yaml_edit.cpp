#include "io/yaml_edit.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"

namespace terramech::detail {
namespace {

// Splits a dotted key into its YAML path: `assumed.<param>` and `uncertainty.<param>.<field>`
// keep the parameter's own dots, and so do a vehicle file's `provenance.<key>` and
// `provenance.<key>.<kind>`.
std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at = key.find('.'); at != std::string::npos; at = key.find('.', start)) {
    parts.push_back(key.substr(start, at - start));
    start = at + 1;
  }
  parts.push_back(key.substr(start));
  if (parts.size() > 2 && parts[0] == "assumed") {
    return {"assumed", key.substr(parts[0].size() + 1)};
  }
  // `provenance.<key>` and `provenance.<key>.<kind>` (a vehicle file's), the key a dotted one.
  if (parts.size() > 2 && parts[0] == "provenance") {
    const std::string& last = parts.back();
    if (last == "stated" || last == "derived" || last == "assumed") {
      return {"provenance",
              key.substr(parts[0].size() + 1, key.size() - parts[0].size() - last.size() - 2),
              last};
    }
    return {"provenance", key.substr(parts[0].size() + 1)};
  }
  if (parts.size() > 3 && parts[0] == "uncertainty") {
    const std::string last = parts.back();
    const std::string middle =
        key.substr(parts[0].size() + 1, key.size() - parts[0].size() - last.size() - 2);
    return {"uncertainty", middle, last};
  }
  return parts;
}

int max_line(const YAML::Node& node) {
  int line = node.Mark().line;
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      line = std::max({line, it->first.Mark().line, max_line(it->second)});
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node)
      line = std::max(line, max_line(item));
  }
  return line;
}

// Byte offset of the end of the plain or quoted scalar starting at `pos`.
std::size_t scalar_end(const std::string& text, std::size_t pos, bool flow) {
  if (pos < text.size() && (text[pos] == '"' || text[pos] == '\'')) {
    const char quote = text[pos];
    std::size_t i = pos + 1;
    while (i < text.size()) {
      if (quote == '"' && text[i] == '\\') {
        i += 2;
        continue;
      }
      if (text[i] == quote) {
        if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          i += 2;
          continue;
        }
        return i + 1;
      }
      ++i;
    }
    return text.size();
  }
  std::size_t i = pos;
  while (i < text.size() && text[i] != '\n') {
    if (text[i] == '#' && i > pos && (text[i - 1] == ' ' || text[i - 1] == '\t')) break;
    if (flow && (text[i] == ',' || text[i] == '}' || text[i] == ']')) break;
    ++i;
  }
  while (i > pos && (text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\r'))
    --i;
  return i;
}

// The position of the `}` that closes the one-line mapping whose `{` is at `open`, skipping
// quoted scalars and nested brackets; npos when it is not found.
std::size_t flow_map_end(const std::string& text, std::size_t open) {
  if (open >= text.size() || text[open] != '{') return std::string::npos;
  int depth = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      i = scalar_end(text, i, true) - 1;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (--depth == 0) return c == '}' ? i : std::string::npos;
    }
  }
  return std::string::npos;
}

std::size_t line_end(const std::string& text, int line) {
  std::size_t pos = 0;
  for (int l = 0; l < line && pos != std::string::npos; ++l) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  if (pos == std::string::npos) return text.size();
  const std::size_t end = text.find('\n', pos);
  return end == std::string::npos ? text.size() : end + 1;
}

std::string nested_block(const std::vector<std::string>& path, std::size_t from, int indent,
                         const std::string& written) {
  std::string out;
  for (std::size_t k = from; k < path.size(); ++k) {
    out.append(static_cast<std::size_t>(indent), ' ');
    out += yaml_scalar(path[k]);
    out += ':';
    if (k + 1 == path.size()) {
      out += ' ';
      out += written;
      out += '\n';
    } else {
      out += "\n";
      indent += 2;
    }
  }
  return out;
}

void flatten(const YAML::Node& node, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
    if (it->second.IsMap()) {
      flatten(it->second, key, out);
    } else if (it->second.IsScalar()) {
      out.emplace_back(key, it->second.Scalar());
    } else if (it->second.IsSequence()) {
      throw InputError(key + ": lists cannot be flattened to one value");
    }
  }
}

}  // namespace

std::string yaml_scalar(const std::string& value) {
  static const std::string kSpecialStart = "-?:,[]{}#&*!|>'\"%@` \t";
  bool plain = !value.empty() && kSpecialStart.find(value.front()) == std::string::npos &&
               value.back() != ' ' && value.back() != ':' &&
               value.find(": ") == std::string::npos && value.find(" #") == std::string::npos &&
               value.find_first_of("\n\t\r{}[],") == std::string::npos;
  static const char* const kReserved[] = {"true", "false", "yes", "no", "null", "~", "on", "off"};
  for (const char* r : kReserved) {
    std::string lower = value;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    if (lower == r) plain = false;
  }
  if (plain) return value;
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string set_yaml_value(const std::string& text, const std::string& dotted_key,
                           const std::string& value, const std::string& origin, bool boolean) {
  if (boolean && value != "true" && value != "false") {
    throw std::logic_error("set_yaml_value: a boolean must be true or false, got " + value);
  }
  // A boolean is written plain; any other value as a string that reads back the same.
  const std::string written = boolean ? value : yaml_scalar(value);
  const YAML::Node root = load_yaml_text(text, origin);
  if (!root.IsMap()) throw InputError(origin + ":1: the file must be a mapping of keys");
  const std::vector<std::string> path = split_key(dotted_key);
  YAML::Node parent = root;
  for (std::size_t k = 0; k < path.size(); ++k) {
    YAML::Node child;
    bool found = false;
    for (auto it = parent.begin(); it != parent.end(); ++it) {
      if (it->first.Scalar() == path[k]) {
        child = it->second;
        found = true;
      }
    }
    const bool last = k + 1 == path.size();
    if (found && last) {
      if (!child.IsScalar() && !child.IsNull()) {
        throw InputError(origin + ": " + dotted_key +
                         " is a section, not a value; set one of "
                         "its keys");
      }
      if (child.IsNull()) break;  // `key:` with no value: rewrite the line below
      const auto pos = static_cast<std::size_t>(child.Mark().pos);
      const bool flow = parent.Style() == YAML::EmitterStyle::Flow;
      const std::size_t end = scalar_end(text, pos, flow);
      return text.substr(0, pos) + written + text.substr(end);
    }
    if (found) {
      if (!child.IsMap()) {
        throw InputError(origin + ": " + path[k] + " is a value, not a section, in " + dotted_key);
      }
      parent = child;
      continue;
    }
    // Missing from here on: add it at the end of the parent's block; a last key missing from a
    // one-line {...} mapping goes before its closing brace (`basis` beside `plus_minus`).
    if (parent.Style() == YAML::EmitterStyle::Flow && last && parent.IsMap()) {
      if (const std::size_t close = flow_map_end(text, static_cast<std::size_t>(parent.Mark().pos));
          close != std::string::npos) {
        std::string entry = parent.size() == 0 ? "" : ", ";
        entry += yaml_scalar(path[k]);
        entry += ": ";
        entry += written;
        return text.substr(0, close) + entry + text.substr(close);
      }
    }
    if (parent.Style() == YAML::EmitterStyle::Flow) {
      throw InputError(origin + ": cannot add " + dotted_key +
                       " to a one-line {...} section; "
                       "write that section in block style");
    }
    int indent = 0;
    std::size_t insert = text.size();
    if (k > 0) {
      indent = parent.begin()->first.Mark().column;
      insert = line_end(text, max_line(parent));
    }
    std::string head = text.substr(0, insert);
    if (!head.empty() && head.back() != '\n') head += '\n';
    return head + nested_block(path, k, indent, written) + text.substr(insert);
  }
  throw InputError(origin + ": " + dotted_key + " has no value to edit; write it in the file");
}

std::string rename_yaml_key(const std::string& text, const std::string& dotted_key,
                            const std::string& new_name, const std::string& origin) {
  const YAML::Node root = load_yaml_text(text, origin);
  const std::vector<std::string> path = split_key(dotted_key);
  YAML::Node parent = root;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!parent.IsMap()) break;
    YAML::Node next;
    for (auto it = parent.begin(); it != parent.end(); ++it) {
      if (it->first.Scalar() != path[k]) continue;
      if (k + 1 == path.size()) {
        const auto pos = static_cast<std::size_t>(it->first.Mark().pos);
        if (text.compare(pos, path[k].size(), path[k]) != 0) {
          throw InputError(origin + ": " + dotted_key + ": write its key without quotes");
        }
        return text.substr(0, pos) + yaml_scalar(new_name) + text.substr(pos + path[k].size());
      }
      next = it->second;
    }
    if (!next) break;
    parent = next;
  }
  throw InputError(origin + ": no " + dotted_key + " to rename");
}

std::vector<std::pair<std::string, std::string>> flatten_yaml(const std::string& text,
                                                              const std::string& origin) {
  const YAML::Node root = load_yaml_text(text, origin);
  if (!root.IsMap()) throw InputError(origin + ":1: the file must be a mapping of keys");
  std::vector<std::pair<std::string, std::string>> out;
  flatten(root, "", out);
  return out;
}

std::string yaml_from_pairs(const std::vector<std::pair<std::string, std::string>>& pairs) {
  // Group by path while keeping first-appearance order.
  struct Entry {
    std::vector<std::string> path;
    std::string value;
  };
  std::vector<Entry> entries;
  for (const auto& [key, value] : pairs)
    entries.push_back({split_key(key), value});
  std::vector<bool> done(entries.size(), false);
  std::string out;
  // Emits every entry whose path starts with `prefix`, at `indent`.
  std::function<void(const std::vector<std::string>&, int)> emit =
      [&](const std::vector<std::string>& prefix, int indent) {
        for (std::size_t i = 0; i < entries.size(); ++i) {
          if (done[i]) continue;
          const auto& p = entries[i].path;
          if (p.size() <= prefix.size() || !std::equal(prefix.begin(), prefix.end(), p.begin())) {
            continue;
          }
          const std::string& name = p[prefix.size()];
          const std::string pad(static_cast<std::size_t>(indent), ' ');
          if (p.size() == prefix.size() + 1) {
            out += pad + yaml_scalar(name) + ": " + yaml_scalar(entries[i].value) + "\n";
            done[i] = true;
          } else {
            out += pad + yaml_scalar(name) + ":\n";
            std::vector<std::string> deeper = prefix;
            deeper.push_back(name);
            emit(deeper, indent + 2);
          }
        }
      };
  emit({}, 0);
  return out;
}

}  // namespace terramech::detail
