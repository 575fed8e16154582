#include "core/phases/stage.hpp"

namespace mesh567 {

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::low_valence: return "low";
    case Stage::subdivide: return "subdivide";
    case Stage::high_valence: return "high";
    case Stage::decimate: return "decimate";
    case Stage::enhance: return "enhance";
  }
  return "unknown";
}

}  // namespace mesh567
