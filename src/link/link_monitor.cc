#include "link/link_monitor.h"

namespace reckon::link {

std::string_view to_string(LinkState s) {
  switch (s) {
    case LinkState::waiting: return "waiting";
    case LinkState::alive: return "alive";
    case LinkState::lost: return "link lost";
  }
  return "?";
}

}  // namespace reckon::link
