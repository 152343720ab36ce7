#include "terramech/vehicle/provenance.hpp"

namespace terramech {

const char* provenance_word(ProvenanceKind kind) {
  switch (kind) {
    case ProvenanceKind::stated:
      return "stated";
    case ProvenanceKind::derived:
      return "derived";
    case ProvenanceKind::assumed:
      return "assumed";
  }
  return "stated";
}

std::vector<std::string> provenance_warnings(const Vehicle& v) {
  std::vector<std::string> out;
  for (const ProvenanceEntry& e : v.provenance.entries) {
    if (e.kind == ProvenanceKind::stated) continue;
    std::string line = e.key;
    if (!e.value.empty()) {
      line += " = ";
      line += e.value;
    }
    line += " is ";
    line += provenance_word(e.kind);
    line += ": ";
    line += e.text;
    out.push_back(std::move(line));
  }
  for (const std::string& key : v.provenance.unknown) {
    // Only while the value is still missing: a study may have set it since.
    const Grousers* g = key == "wheels.grousers.height" && v.wheels   ? &v.wheels->grousers
                        : key == "tracks.grousers.height" && v.tracks ? &v.tracks->grousers
                                                                      : nullptr;
    if (g != nullptr && (g->count == 0 || g->height > 0.0)) continue;
    std::string line = key;
    line += " is not given (no source gives it)";
    if (g != nullptr) {
      line += ": the ";
      line += std::to_string(g->count);
      line += " grousers are left out of the models, which take the ";
      line += v.wheels ? "wheel" : "track";
      line += " as smooth";
    }
    out.push_back(std::move(line));
  }
  if (v.chassis && !v.chassis->assumed.empty()) {
    std::string line = "chassis values assumed: ";
    line += v.chassis->assumed;
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace terramech
