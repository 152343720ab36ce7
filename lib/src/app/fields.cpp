#include "terramech/app/fields.hpp"

#include "terramech/app/face.hpp"
#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

namespace terramech::app {

bool given(const Field& field) {
  struct Given {
    bool operator()(const std::string* s) const { return !s->empty(); }
    bool operator()(const std::vector<std::string>* v) const { return !v->empty(); }
    bool operator()(const bool* b) const { return *b; }
    bool operator()(const double*) const { return true; }
  };
  return std::visit(Given{}, field.target);
}

const Field* find_field(const Fields& fields, std::string_view name) {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

void check(const Fields& fields) {
  for (const Field& f : fields) {
    if (f.required && !given(f)) throw InputError(spelled(f.name) + " is required");
    if (!given(f)) continue;
    for (const std::string_view other : f.excludes) {
      const Field* o = find_field(fields, other);
      if (o != nullptr && given(*o)) {
        throw InputError(spelled(f.name) + " excludes " + spelled(other) + "; give one of them");
      }
    }
    if (f.choices.empty()) continue;
    const auto* text = std::get_if<std::string*>(&f.target);
    if (text == nullptr) continue;
    bool allowed = false;
    std::string list;
    for (const std::string_view c : f.choices) {
      allowed = allowed || **text == c;
      list += (list.empty() ? "" : ", ") + std::string(c);
    }
    if (!allowed) {
      throw InputError(spelled(f.name) + ": must be one of " + list + ", got \"" +
                       one_line(**text) + "\"");
    }
  }
}

Fields operator+(Fields fields, Fields more) {
  for (Field& f : more)
    fields.push_back(std::move(f));
  return fields;
}

}  // namespace terramech::app
