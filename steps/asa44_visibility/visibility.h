// visibility.h - asa44: a node's visibility at a tick, as Max plays it. 0 hides the node, 1 shows
// it, a value between fades it: it multiplies the opacity of every part of the node. Max clamps the
// value to 0..1 (a curve that overshoots 1 stays fully visible), and a node inherits its parent's
// visibility (Max's "Inherit Visibility", on unless turned off; the exporter does not write it).
#pragma once

#include <vector>

#include "ase_data.h"

namespace ase {

// The track's value at `tick`, clamped to 0..1; 1 for a track without keys.
float VisibilityAt(const AseVisibility& track, double tick);
// Every node's visibility at `tick`: its own times its parent's (parents come first).
void NodeVisibilities(const AseFile& file, double tick, std::vector<float>& visibility);

}  // namespace ase
