#include "common/model_path.h"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace ase {

std::string ModelsDir() {
    const char* env = std::getenv("ASE_MODELS_DIR");
    if (env != nullptr && *env != '\0') return env;
    return ASE_MODELS_DIR;
}

std::string ResolveModelPath(const std::string& given, const std::string& defaultName) {
    fs::path path = given.empty() ? fs::path(ModelsDir()) / defaultName : fs::path(given);
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    return (ec ? path : absolute).lexically_normal().string();
}

}  // namespace ase
