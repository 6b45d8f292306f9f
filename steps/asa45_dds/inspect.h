// inspect.h - the commands that only print and exit (main.cpp's RunCommand runs them):
// each lesson's look at what it read, defined in that lesson's own code.
#pragma once

#include "ase_data.h"
#include "common/options.h"

namespace ase {

// asa21 (section 2.1): --print-tm (ase_node.cpp)
void PrintMatrices(const AseFile& file);

// asa23 (section 2.2): --print-scene (ase_scene.cpp)
void PrintScene(const AseScene& scene, const ViewerOptions& options);

// asa24 (section 2.3): --print-tracks (ase_track.cpp)
void PrintTracks(const AseFile& file);

// asa31 (section 3.1): --print-materials (ase_submaterial.cpp)
void PrintMaterials(const AseFile& file);

// asa34 (section 3.4): --compare-normals (normals.cpp); returns the exit code, 0 or 1
int CompareNormals(const AseFile& file);

// asa35 (section 3.5): --print-lights (light.cpp)
void PrintLights(const AseFile& file);

}  // namespace ase
