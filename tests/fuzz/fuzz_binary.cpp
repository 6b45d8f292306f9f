// tests/fuzz/fuzz_binary.cpp - libFuzzer target of asa38's binary reader (section 3.8) (asa38 on).
// An input that starts with the binary magic is read by LoadBinaryFile and must pass every
// check of fuzz_model.h. Any other input is read as text (LoadAseFile); when it loads, it is
// written as a binary file and read back, and the round trip must give the same arrays,
// names and parents: so the writer is fuzzed too, and the text seeds reach the binary reader.
// A binary input is read twice: as it is, and with its checksum made right (see below).
#include <cstring>
#include <vector>

#include "binary_format.h"
#include "fuzz_model.h"

namespace {

template <class T>
bool SameArray(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool SameFloats(const float* a, const float* b, std::size_t count) { return std::memcmp(a, b, count * sizeof(float)) == 0; }

// The whole AseMaterial: every field, and the sub-materials' (the text nests 4 deep at most).
void CheckSameMaterial(const ase::AseMaterial& a, const ase::AseMaterial& b) {
    FUZZ_CHECK(a.name == b.name && a.bitmap == b.bitmap && a.bitmapLine == b.bitmapLine);
    FUZZ_CHECK(SameFloats(a.diffuse, b.diffuse, 3) && SameFloats(a.ambient, b.ambient, 3) && SameFloats(a.specular, b.specular, 3));
    FUZZ_CHECK(SameFloats(&a.shine, &b.shine, 1) && SameFloats(&a.shineStrength, &b.shineStrength, 1) &&
               SameFloats(&a.transparency, &b.transparency, 1));
    FUZZ_CHECK(std::memcmp(&a.uv, &b.uv, sizeof a.uv) == 0);
    FUZZ_CHECK(a.numSubMtls == b.numSubMtls && a.numSubMtlsLine == b.numSubMtlsLine && a.submaterialLines == b.submaterialLines);
    FUZZ_CHECK(a.submaterials.size() == b.submaterials.size());
    for (std::size_t k = 0; k < a.submaterials.size(); ++k) CheckSameMaterial(a.submaterials[k], b.submaterials[k]);
}

// The rest of what the binary file holds (the whole AseFile).
void CheckSameRest(const ase::AseFile& text, const ase::AseFile& binary) {
    for (std::size_t g = 0; g < text.geometries.size(); ++g) {
        const ase::AseMesh &a = text.geometries[g], &b = binary.geometries[g];
        FUZZ_CHECK(a.nodeName == b.nodeName && a.hasWireColor == b.hasWireColor && SameFloats(a.wireColor, b.wireColor, 3));
        FUZZ_CHECK(SameArray(a.faceMtlIds, b.faceMtlIds) && SameArray(a.cvertices, b.cvertices) && SameArray(a.cfaces, b.cfaces));
        FUZZ_CHECK(SameArray(a.faceSmoothing, b.faceSmoothing) && SameArray(a.faceNormals, b.faceNormals) &&
                   SameArray(a.cornerNormals, b.cornerNormals));
    }
    for (std::size_t m = 0; m < text.materials.size(); ++m) CheckSameMaterial(text.materials[m], binary.materials[m]);
    for (std::size_t n = 0; n < text.nodes.size(); ++n) {
        const ase::AseNode &a = text.nodes[n], &b = binary.nodes[n];
        FUZZ_CHECK(a.parentName == b.parentName && a.line == b.line && std::memcmp(&a.tmLocal, &b.tmLocal, sizeof a.tmLocal) == 0);
    }
    FUZZ_CHECK(text.lights.size() == binary.lights.size());
    for (std::size_t l = 0; l < text.lights.size(); ++l) {
        const ase::AseLight &a = text.lights[l], &b = binary.lights[l];
        FUZZ_CHECK(a.type == b.type && a.typeName == b.typeName && a.node == b.node && a.on == b.on);
        FUZZ_CHECK(std::memcmp(&a.color, &b.color, sizeof a.color) == 0 && SameFloats(&a.intensity, &b.intensity, 1) &&
                   SameFloats(&a.hotspot, &b.hotspot, 1) && SameFloats(&a.falloff, &b.falloff, 1));
    }
    FUZZ_CHECK(text.scene.frameSpeed == binary.scene.frameSpeed && text.textSource == binary.textSource);
}

// What binary_format.h says the file holds: the whole AseFile (the rest in CheckSameRest).
void CheckSame(const ase::AseFile& text, const ase::AseFile& binary) {
    FUZZ_CHECK(text.geometries.size() == binary.geometries.size());
    for (std::size_t g = 0; g < text.geometries.size(); ++g) {
        const ase::AseMesh &a = text.geometries[g], &b = binary.geometries[g];
        FUZZ_CHECK(SameArray(a.vertices, b.vertices) && SameArray(a.faces, b.faces));
        FUZZ_CHECK(SameArray(a.tvertices, b.tvertices) && SameArray(a.tfaces, b.tfaces));
        FUZZ_CHECK(SameArray(a.worldVertices, b.worldVertices));
        FUZZ_CHECK(a.node == b.node && a.materialRef == b.materialRef);
    }
    FUZZ_CHECK(text.materials.size() == binary.materials.size());
    FUZZ_CHECK(text.nodes.size() == binary.nodes.size());
    for (std::size_t n = 0; n < text.nodes.size(); ++n) {
        const ase::AseNode &a = text.nodes[n], &b = binary.nodes[n];
        FUZZ_CHECK(a.name == b.name && a.kind == b.kind && a.parent == b.parent);
        FUZZ_CHECK(std::memcmp(&a.tmWorld, &b.tmWorld, sizeof a.tmWorld) == 0);
        FUZZ_CHECK(SameArray(a.track.position, b.track.position) && SameArray(a.track.rotation, b.track.rotation) &&
                   SameArray(a.track.scale, b.track.scale));
    }
    FUZZ_CHECK(text.scene.ticksPerFrame == binary.scene.ticksPerFrame);
    FUZZ_CHECK(text.scene.firstFrame == binary.scene.firstFrame && text.scene.lastFrame == binary.scene.lastFrame);
    CheckSameRest(text, binary);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::WriteInput(data, size);
    const bool binary = size >= sizeof ase::binary::kMagic &&
                        std::memcmp(data, ase::binary::kMagic, sizeof ase::binary::kMagic) == 0;
    try {
        if (binary) {
            try {
                fuzz::CheckFile(ase::binary::LoadBinaryFile(path));
            } catch (const ase::InputError& e) {
                fuzz::CheckError(e, path, size, true);
            }
            // Most mutations break the checksum, which is checked before the sections are
            // decoded: the same bytes again with the checksum made right, to reach the decoder.
            if (size > ase::binary::kHeaderSize) {
                std::vector<std::uint8_t> sealed(data, data + size);
                std::uint64_t sum = ase::binary::Fnv1a(sealed.data() + ase::binary::kHeaderSize,
                                                       size - ase::binary::kHeaderSize);
                std::memcpy(&sealed[32], &sum, sizeof sum);  // little-endian, as the format is
                const std::string& resealed = fuzz::WriteInput(sealed.data(), sealed.size());
                fuzz::CheckFile(ase::binary::LoadBinaryFile(resealed));
            }
            return 0;
        }
        ase::AseFile text = ase::LoadAseFile(path);
        fuzz::CheckFile(text);  // what the text gives must already be sound (finding 10 was not)
#if ASE_STEP_NUMBER >= 42
        // asa42 on: the writer refuses key-framed tracks, naming the text file and the node's
        // line, as --write does (main.cpp gives it the model's path the same way).
        if (text.textSource.empty()) text.textSource = path;
#endif
        static const std::string written = fuzz::MemoryFile("ase-fuzz-binary");
        ase::binary::WriteBinaryFile(text, written);
        ase::AseFile back = ase::binary::LoadBinaryFile(written);  // a file we wrote: it must load
        fuzz::CheckFile(back);
        CheckSame(text, back);
    } catch (const ase::InputError& e) {
        fuzz::CheckError(e, path, size, binary);
    }
    return 0;
}
