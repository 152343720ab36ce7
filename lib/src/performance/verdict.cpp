#include "terramech/performance/verdict.hpp"

namespace terramech {

std::vector<Status> statuses(const VehiclePerformance& p) {
  std::vector<Status> out;
  if (p.immobilised) out.push_back(Status::immobilised);
  if (p.tipped) out.push_back(Status::tips_over);
  if (p.operating_point.forced) {
    out.push_back(Status::forced_slip);
  } else if (!p.operating_point.feasible && !p.immobilised && !p.tipped) {
    out.push_back(Status::cannot_climb);
  }
  if (!p.valid && !p.immobilised && !p.tipped) out.push_back(Status::outside_validity);
  if (out.empty()) out.push_back(Status::ok);
  return out;
}

Status status(const VehiclePerformance& p) {
  return statuses(p).front();
}

std::string_view status_name(Status s) {
  switch (s) {
    case Status::immobilised:
      return "immobilised";
    case Status::tips_over:
      return "tips_over";
    case Status::forced_slip:
      return "forced_slip";
    case Status::cannot_climb:
      return "cannot_climb";
    case Status::outside_validity:
      return "outside_validity";
    case Status::ok:
      break;
  }
  return "ok";
}

}  // namespace terramech
