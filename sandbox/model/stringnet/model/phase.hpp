#pragma once
// The four phases of StringNet herding [T21 §II-A], per defender group.
#include <optional>
#include <string_view>

namespace stringnet {

enum class Phase { gathering, seeking, enclosing, herding, done };

inline const char* phase_name(Phase p) {
  switch (p) {
    case Phase::gathering: return "gathering";
    case Phase::seeking: return "seeking";
    case Phase::enclosing: return "enclosing";
    case Phase::herding: return "herding";
    case Phase::done: return "done";
  }
  return "?";
}

inline std::optional<Phase> parse_phase(std::string_view s) {
  for (Phase p : {Phase::gathering, Phase::seeking, Phase::enclosing, Phase::herding, Phase::done})
    if (s == phase_name(p)) return p;
  return std::nullopt;
}

/// Herding and done hold the swarm in a closed net (the net closed before herding started)
/// [T21 §III-D].
inline bool phase_holds_closed_net(Phase p) { return p == Phase::herding || p == Phase::done; }

/// The one net-closed rule: a group's net is closed when its closing string is attached, or when
/// it herds (or holds) the swarm in the closed net [T21 §III-D].
inline bool net_closed(bool closing_string_attached, Phase p) {
  return closing_string_attached || phase_holds_closed_net(p);
}

/// Frame folder of a phase: 1-gathering, 2-seeking, 3-enclosing, 4-herding (done frames go to 4).
inline const char* phase_folder(Phase p) {
  switch (p) {
    case Phase::gathering: return "1-gathering";
    case Phase::seeking: return "2-seeking";
    case Phase::enclosing: return "3-enclosing";
    default: return "4-herding";
  }
}

}  // namespace stringnet
