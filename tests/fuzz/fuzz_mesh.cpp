// tests/fuzz/fuzz_mesh.cpp - libFuzzer target of the mesh parser, from asa03 (section 1.3)
// on, built against each step's own copy: LoadAseMesh (asa03 to asa06, the first
// *GEOMOBJECT) or LoadAseFile (asa11 on, every object, materials, nodes, tracks),
// then the consistency checks of fuzz_model.h.
#include "fuzz_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::WriteInput(data, size);
    try {
#if ASE_STEP_NUMBER < 11
        fuzz::CheckMesh(ase::LoadAseMesh(path));
#else
        fuzz::CheckFile(ase::LoadAseFile(path));
#endif
    } catch (const ase::InputError& e) {
        fuzz::CheckError(e, path, size);
    }
    return 0;
}
