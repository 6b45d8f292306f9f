// ase_submaterial.cpp - asa31 (section 3.1): the whole material. A Standard material's colours,
// shine and transparency, the sub-materials of a Multi/Sub-Object material and each face's
// *MESH_MTLID; asa32 (section 3.2): where its diffuse map lies (offset, tiling, angle) and the
// mesh's vertex colours.
#include "ase_parser.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "inspect.h"
#include "material_draw.h"

namespace ase {

size_t FindKey(std::string_view line, std::string_view key) {
    for (size_t at = line.find('*'); at != std::string_view::npos; at = line.find('*', at + 1))
        if (KeyIs(line.substr(at), key)) return at;
    return std::string_view::npos;
}

namespace {
void ReadColor(ValueScanner values, float (&color)[3]) {
    for (float& c : color) c = values.Float("colour");
}
}  // namespace

// A line of a *MATERIAL or *SUBMATERIAL block that asa13 did not read; false if it is none of them.
bool AseParser::ReadMaterialValue(AseMaterial& material, const std::string& line, int nesting) {
    if (KeyIs(line, "*MATERIAL_NAME")) {
        material.name = ValueScanner(reader_, line).Quoted("material name");
    } else if (KeyIs(line, "*MATERIAL_AMBIENT")) {
        ReadColor(ValueScanner(reader_, line), material.ambient);
    } else if (KeyIs(line, "*MATERIAL_SPECULAR")) {
        ReadColor(ValueScanner(reader_, line), material.specular);
    } else if (KeyIs(line, "*MATERIAL_SHINE")) {
        material.shine = ValueScanner(reader_, line).Float("shine");
    } else if (KeyIs(line, "*MATERIAL_SHINESTRENGTH")) {
        material.shineStrength = ValueScanner(reader_, line).Float("shine strength");
    } else if (KeyIs(line, "*MATERIAL_TRANSPARENCY")) {
        material.transparency = std::clamp(ValueScanner(reader_, line).Float("transparency"), 0.0f, 1.0f);
    } else if (KeyIs(line, "*NUMSUBMTLS")) {
        // The count comes before the blocks, as *MATERIAL_COUNT does; the blocks are numbered.
        material.numSubMtls = ReadCount(reader_, line, "sub-material count", fileSize_);
        material.numSubMtlsLine = reader_.Line();
        material.submaterials.assign(size_t(material.numSubMtls), AseMaterial());
        material.submaterialLines.assign(size_t(material.numSubMtls), 0);
    } else if (OpensBlock(reader_, line, "*SUBMATERIAL") && nesting < 4) {  // real files nest one level
        int index = ValueScanner(reader_, line).Int("sub-material number");
        if (material.numSubMtlsLine == 0) reader_.Fail("*SUBMATERIAL " + std::to_string(index) + " comes before *NUMSUBMTLS");
        if (index < 0 || index >= material.numSubMtls)
            reader_.Fail("*SUBMATERIAL " + std::to_string(index) + " is outside *NUMSUBMTLS " +
                         std::to_string(material.numSubMtls));
        if (material.submaterialLines[size_t(index)] != 0)
            reader_.Fail("*SUBMATERIAL " + std::to_string(index) + " was given before, at line " +
                         std::to_string(material.submaterialLines[size_t(index)]));
        material.submaterialLines[size_t(index)] = reader_.Line();
        ReadMaterial(material.submaterials[size_t(index)], nesting + 1);
    } else {
        return false;
    }
    return true;
}

// At the end of a material block: *NUMSUBMTLS promised as many blocks as it counts.
void AseParser::CheckSubmaterials(const AseMaterial& material) {
    int given = int(std::count_if(material.submaterialLines.begin(), material.submaterialLines.end(),
                                  [](int line) { return line != 0; }));
    if (given != material.numSubMtls)
        throw InputError(reader_.Path(), material.numSubMtlsLine,
                         "*NUMSUBMTLS " + std::to_string(material.numSubMtls) + ", but the material has " +
                             std::to_string(given) + " *SUBMATERIAL blocks");
}

// The placement of a *MAP_DIFFUSE; false if the line is none of it.
bool AseParser::ReadMapPlacement(AseMaterial& material, const std::string& line) {
    AseUvTransform& uv = material.uv;
    if (KeyIs(line, "*UVW_U_OFFSET")) uv.uOffset = ValueScanner(reader_, line).Float("offset");
    else if (KeyIs(line, "*UVW_V_OFFSET")) uv.vOffset = ValueScanner(reader_, line).Float("offset");
    else if (KeyIs(line, "*UVW_U_TILING")) uv.uTiling = ValueScanner(reader_, line).Float("tiling");
    else if (KeyIs(line, "*UVW_V_TILING")) uv.vTiling = ValueScanner(reader_, line).Float("tiling");
    else if (KeyIs(line, "*UVW_ANGLE")) uv.angle = ValueScanner(reader_, line).Float("angle");
    else return false;
    return true;
}

// "*MESH_FACE 3: A: .. *MESH_SMOOTHING 1 *MESH_MTLID 2": the id after *MESH_MTLID, 0 when
// the line has none. Any id is allowed: the model takes it modulo the sub-material count.
int AseParser::FaceMtlId(const std::string& line, int face) {
    size_t at = FindKey(line, "*MESH_MTLID");
    if (at == std::string::npos) return 0;
    int id = ValueScanner(reader_, std::string_view(line).substr(at)).Int("material id");
    if (id < 0) reader_.Fail("*MESH_FACE " + std::to_string(face) + " has *MESH_MTLID " + std::to_string(id) + ", which is negative");
    return id;
}

// *MESH_NUMCVERTEX n  *MESH_CVERTLIST { .. }  *MESH_NUMCVFACES n  *MESH_CFACELIST { .. }
bool AseParser::ReadMeshColors(AseMesh& mesh, const std::string& line, int numFaces, int& numCVertex, int& numCVFaces) {
    if (KeyIs(line, "*MESH_NUMCVERTEX")) {
        numCVertex = ReadCount(reader_, line, "colour vertex count", fileSize_);
    } else if (OpensBlock(reader_, line, "*MESH_CVERTLIST")) {
        if (numCVertex < 0) reader_.Fail("*MESH_CVERTLIST comes before *MESH_NUMCVERTEX");
        ReadColorVertexList(mesh, numCVertex);
    } else if (KeyIs(line, "*MESH_NUMCVFACES") || KeyIs(line, "*MESH_NUMCFACES")) {
        numCVFaces = ReadCount(reader_, line, "colour face count", fileSize_);
        if (numCVFaces != std::max(numFaces, 0))
            reader_.Fail(std::string(KeyOf(line)) + " " + std::to_string(numCVFaces) + " differs from *MESH_NUMFACES " +
                         std::to_string(std::max(numFaces, 0)));
        if (KeyIs(line, "*MESH_NUMCFACES"))  // asa41 (section 4.1): Blender 2.49's script's name for it
            Warn(reader_.Path(), reader_.Line(), "*MESH_NUMCFACES is read as *MESH_NUMCVFACES, the colour face count");
    } else if (OpensBlock(reader_, line, "*MESH_CFACELIST")) {
        if (numCVFaces < 0) reader_.Fail("*MESH_CFACELIST comes before *MESH_NUMCVFACES");
        ReadColorFaceList(mesh, numCVFaces, int(mesh.cvertices.size()));
    } else {
        return false;
    }
    return true;
}

// *MESH_VERTCOL i r g b
void AseParser::ReadColorVertexList(AseMesh& mesh, int count) {
    mesh.cvertices.assign(size_t(count), AseVertex{1, 1, 1});
    int depth = reader_.Depth(), read = 0;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*MESH_VERTCOL")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int index = values.Int("colour vertex number");
        if (index < 0 || index >= count)
            reader_.Fail("*MESH_VERTCOL " + std::to_string(index) + " is outside *MESH_NUMCVERTEX " + std::to_string(count));
        AseVertex& c = mesh.cvertices[size_t(index)];
        c.x = values.Float("red");
        c.y = values.Float("green");
        c.z = values.Float("blue");
        ++read;
    }
    if (read != count)
        reader_.Fail("*MESH_CVERTLIST has " + std::to_string(read) + " colours, but *MESH_NUMCVERTEX says " +
                     std::to_string(count));
}

// *MESH_CFACE i a b c, read a, c, b like the faces.
void AseParser::ReadColorFaceList(AseMesh& mesh, int count, int numCVertex) {
    mesh.cfaces.assign(size_t(count), AseFace{0, 0, 0});
    int depth = reader_.Depth(), read = 0;
    std::string line;
    auto corner = [&](ValueScanner& values, int face) {
        int c = values.Int("colour vertex");
        if (c < 0 || c >= numCVertex)
            reader_.Fail("*MESH_CFACE " + std::to_string(face) + " uses colour vertex " + std::to_string(c) +
                         ", but the mesh has " + std::to_string(numCVertex) + " colour vertices");
        return c;
    };
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*MESH_CFACE")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int index = values.Int("colour face number");
        if (index < 0 || index >= count)
            reader_.Fail("*MESH_CFACE " + std::to_string(index) + " is outside *MESH_NUMCVFACES " + std::to_string(count));
        AseFace& f = mesh.cfaces[size_t(index)];
        f.a = corner(values, index);
        f.c = corner(values, index);
        f.b = corner(values, index);
        ++read;
    }
    if (read != count)
        reader_.Fail("*MESH_CFACELIST has " + std::to_string(read) + " colour faces, but *MESH_NUMCVFACES says " +
                     std::to_string(count));
}

// asa31 --print-materials: every material and sub-material, and how many faces of each
// geometry use each one (ids taken modulo the sub-material count).
namespace {

void PrintMaterial(const AseMaterial& m, const std::string& label) {
    std::printf("%s \"%s\"  diffuse %.4f %.4f %.4f  ambient %.4f %.4f %.4f  specular %.4f %.4f %.4f\n", label.c_str(),
                m.name.c_str(), m.diffuse[0], m.diffuse[1], m.diffuse[2], m.ambient[0], m.ambient[1], m.ambient[2],
                m.specular[0], m.specular[1], m.specular[2]);
    std::printf("    shine %.4f  strength %.4f  transparency %.4f", m.shine, m.shineStrength, m.transparency);
    if (!m.bitmap.empty())
        std::printf("  map \"%s\" offset %.4f %.4f tiling %.4f %.4f angle %.4f", m.bitmap.c_str(), m.uv.uOffset,
                    m.uv.vOffset, m.uv.uTiling, m.uv.vTiling, m.uv.angle);
    std::printf("\n");
}

}  // namespace

void PrintMaterials(const AseFile& file) {
    for (size_t i = 0; i < file.materials.size(); ++i) {
        const AseMaterial& top = file.materials[i];
        PrintMaterial(top, "material " + std::to_string(i));
        for (size_t k = 0; k < top.submaterials.size(); ++k)
            PrintMaterial(top.submaterials[k], "  sub-material " + std::to_string(k));
    }
    for (const AseMesh& mesh : file.geometries) {
        std::printf("%s: material %d", mesh.nodeName.c_str(), mesh.materialRef);
        if (mesh.materialRef >= 0) {
            const AseMaterial& top = file.materials[size_t(mesh.materialRef)];
            std::vector<int> faces(top.submaterials.empty() ? 1 : top.submaterials.size(), 0);
            for (int id : mesh.faceMtlIds) ++faces[size_t(SubmaterialOf(top, id))];
            std::printf(", faces per sub-material:");
            for (size_t k = 0; k < faces.size(); ++k) std::printf(" %d", faces[k]);
        }
        std::printf("%s\n", mesh.cfaces.empty() ? "" : ", vertex colours");
    }
}

}  // namespace ase
