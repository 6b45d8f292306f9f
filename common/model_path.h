// common/model_path.h - finds a model file without depending on the working directory.
//
// A path given on the command line is used as it is (relative to the current
// directory). Without one, the step's lesson model is taken from the models
// folder: $ASE_MODELS_DIR when set, else the folder compiled in by CMake.
// Either way the result is made absolute, so an error names the full path tried.
#pragma once

#include <string>

namespace ase {

// The folder that holds the lesson models.
std::string ModelsDir();

// The absolute path of the model to open: `given` if not empty, else defaultName in ModelsDir().
std::string ResolveModelPath(const std::string& given, const std::string& defaultName);

}  // namespace ase
