// ase_visibility.cpp - asa44: what makes a part show through. A material's two sides, its
// self-illumination and opacity map and how it is blended; a node's *NODE_VISIBILITY_TRACK.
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

// *NODE_VISIBILITY_TRACK { one of *CONTROL_FLOAT_SAMPLE "class" {..}, *CONTROL_FLOAT_LINEAR {..}
// (both: *CONTROL_FLOAT_KEY tick value) or *CONTROL_FLOAT_BEZIER {..} }
void AseParser::ReadVisibilityTrack(AseVisibility& track) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        bool bezier = OpensBlock(reader_, line, "*CONTROL_FLOAT_BEZIER");
        if (!bezier && !OpensBlock(reader_, line, "*CONTROL_FLOAT_SAMPLE") && !OpensBlock(reader_, line, "*CONTROL_FLOAT_LINEAR")) {
            if (!line.empty() && line.back() == '{')
                Warn(reader_.Path(), reader_.Line(), std::string(KeyOf(line)) + " is not read (sampled, linear and "
                                                     "Bezier visibility are); the node stays visible");
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        track = AseVisibility{{}, bezier};
        const char* key = bezier ? "*CONTROL_BEZIER_FLOAT_KEY" : "*CONTROL_FLOAT_KEY";
        int inner = reader_.Depth();
        while (NextInBlock(reader_, inner, line)) {
            if (!KeyIs(line, key)) {
                SkipBlockIfOpened(reader_, line);
                continue;
            }
            ValueScanner values(reader_, line);
            int tick = ReadTick(values, track.keys.empty() ? 0 : track.keys.back().tick, track.keys.empty());
            AseVisibilityKey k{tick, values.Float("visibility"), 0, 0};
            if (bezier) k.inTangent = values.Float("in tangent"), k.outTangent = values.Float("out tangent");
            track.keys.push_back(k);
        }
    }
}

}  // namespace ase
