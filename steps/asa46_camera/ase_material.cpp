// ase_material.cpp - asa13 (section 1.7): what a texture needs: the *MATERIAL_LIST with
// its bitmaps, and each mesh's texture vertices and texture faces.
#include "ase_parser.h"

namespace ase {

// asa13 (section 1.7): *MATERIAL_LIST { *MATERIAL_COUNT n  *MATERIAL i { ... } ... }
void AseParser::ReadMaterialList(std::vector<AseMaterial>& materials) {
    int depth = reader_.Depth(), count = -1;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*MATERIAL_COUNT")) {
            count = ReadCount(reader_, line, "material count", fileSize_);
            materials.assign(size_t(count), AseMaterial());
        } else if (OpensBlock(reader_, line, "*MATERIAL")) {
            int index = ValueScanner(reader_, line).Int("material number");
            if (index < 0 || index >= count)
                reader_.Fail("*MATERIAL " + std::to_string(index) + " is outside *MATERIAL_COUNT " + std::to_string(count));
            ReadMaterial(materials[size_t(index)], 0);
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
}

// The inside of a *MATERIAL or *SUBMATERIAL block.
void AseParser::ReadMaterial(AseMaterial& material, int nesting) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*MATERIAL_DIFFUSE")) {
            ValueScanner values(reader_, line);
            for (float& c : material.diffuse) c = values.Float("colour");
        } else if (OpensBlock(reader_, line, "*MAP_DIFFUSE")) {
            ReadDiffuseMap(material);
        } else if (ReadMaterialValue(material, line, nesting)) {  // asa31: ase_submaterial.cpp
        } else if (ReadMaterialLook(material, line)) {  // asa44: ase_visibility.cpp
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    CheckSubmaterials(material);  // asa31
}

// *MAP_DIFFUSE { ... *BITMAP "path" ... }
void AseParser::ReadDiffuseMap(AseMaterial& material) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*BITMAP")) {
            material.bitmap = ValueScanner(reader_, line).Quoted("bitmap path");
            material.bitmapLine = reader_.Line();
        } else if (ReadMapPlacement(material, line)) {  // asa32: ase_submaterial.cpp
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
}

// asa13 (section 1.7): *MESH_TVERT i u v w, stored as u, 1 - v (Max's v runs up the
// image, Direct3D's down; w is not used).
void AseParser::ReadTexVertexList(AseMesh& mesh, int count) {
    mesh.tvertices.assign(size_t(count), AseTexVertex{0, 0});
    int depth = reader_.Depth(), read = 0;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*MESH_TVERT")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int index = values.Int("texture vertex number");
        if (index < 0 || index >= count)
            reader_.Fail("*MESH_TVERT " + std::to_string(index) + " is outside *MESH_NUMTVERTEX " + std::to_string(count));
        AseTexVertex& t = mesh.tvertices[size_t(index)];
        t.u = values.Float("u");
        t.v = 1.0f - values.Float("v");
        ++read;
    }
    if (read != count)
        reader_.Fail("*MESH_TVERTLIST has " + std::to_string(read) + " texture vertices, but *MESH_NUMTVERTEX says " +
                     std::to_string(count));
}

// asa13 (section 1.7): *MESH_TFACE i a b c, read a, c, b like the faces.
void AseParser::ReadTexFaceList(AseMesh& mesh, int count, int numTVertex) {
    mesh.tfaces.assign(size_t(count), AseFace{0, 0, 0});
    int depth = reader_.Depth(), read = 0;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*MESH_TFACE")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int index = values.Int("texture face number");
        if (index < 0 || index >= count)
            reader_.Fail("*MESH_TFACE " + std::to_string(index) + " is outside *MESH_NUMTVFACES " + std::to_string(count));
        AseFace& f = mesh.tfaces[size_t(index)];
        f.a = TexVertexIndex(values, index, numTVertex);
        f.c = TexVertexIndex(values, index, numTVertex);
        f.b = TexVertexIndex(values, index, numTVertex);
        ++read;
    }
    if (read != count)
        reader_.Fail("*MESH_TFACELIST has " + std::to_string(read) + " texture faces, but *MESH_NUMTVFACES says " +
                     std::to_string(count));
}

int AseParser::TexVertexIndex(ValueScanner& values, int face, int numTVertex) {
    int t = values.Int("texture vertex");
    if (t < 0 || t >= numTVertex)
        reader_.Fail("*MESH_TFACE " + std::to_string(face) + " uses texture vertex " + std::to_string(t) +
                     ", but the mesh has " + std::to_string(numTVertex) + " texture vertices");
    return t;
}


}  // namespace ase
