#include "stringnet/controllers/held_line.hpp"

#include <algorithm>

namespace stringnet {

HeldLine::HeldLine(const Scenario& s) : hold_(s) {}

void HeldLine::act(const Observation& obs, Commands& cmd) {
  hold_.act(obs, cmd);
  for (int j = 0; j + 1 < static_cast<int>(obs.defenders.size()); ++j) {
    const StringLink l = make_link(j, j + 1);
    if (!std::binary_search(obs.strings.begin(), obs.strings.end(), l)) cmd.attach.push_back(l);
  }
}

std::unique_ptr<Controller> HeldLine::clone() const { return std::make_unique<HeldLine>(*this); }

}  // namespace stringnet
