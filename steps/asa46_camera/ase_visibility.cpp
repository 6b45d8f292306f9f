// ase_visibility.cpp - asa44: what makes a part show through: a material's two sides, its
// self-illumination and opacity map and how it is blended (the node's *NODE_VISIBILITY_TRACK is
// asa42's float track, ase_keys.cpp).
#include "ase_parser.h"

#include <algorithm>
#include <string>

#include "common/error.h"

namespace ase {

// A line of a *MATERIAL block for this lesson; false if it is none of them.
bool AseParser::ReadMaterialLook(AseMaterial& material, const std::string& line) {
    if (KeyIs(line, "*MATERIAL_TWOSIDED")) {
        material.twoSided = true;
    } else if (KeyIs(line, "*MATERIAL_SELFILLUM")) {
        material.selfIllum = std::clamp(ValueScanner(reader_, line).Float("self-illumination"), 0.0f, 1.0f);
    } else if (KeyIs(line, "*MATERIAL_XP_TYPE")) {
        std::string_view type = Trim(std::string_view(line).substr(KeyOf(line).size()));
        if (KeyIs(type, "Additive")) material.blend = AseMaterial::kAdditive;
        else if (KeyIs(type, "Subtractive")) material.blend = AseMaterial::kSubtractive;
        else if (!KeyIs(type, "Filter"))
            Warn(reader_.Path(), reader_.Line(), "*MATERIAL_XP_TYPE \"" + std::string(type) + "\" is none of Filter, "
                                                 "Subtractive, Additive; blending as Filter");
    } else if (OpensBlock(reader_, line, "*MAP_SELFILLUM") || OpensBlock(reader_, line, "*MAP_OPACITY")) {
        AseMaterial map;  // read as a diffuse map, for its bitmap (placed as the diffuse map is)
        ReadDiffuseMap(map);
        bool opacity = KeyIs(line, "*MAP_OPACITY");
        (opacity ? material.opacityBitmap : material.selfIllumBitmap) = map.bitmap;
        (opacity ? material.opacityLine : material.selfIllumLine) = map.bitmapLine;
    } else {
        return false;
    }
    return true;
}

}  // namespace ase
