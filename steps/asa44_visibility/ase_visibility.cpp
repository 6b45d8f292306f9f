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
    } else if (OpensBlock(reader_, line, "*MAP_SELFILLUM")) {
        ReadMapBitmap(material.selfIllumBitmap, material.selfIllumLine);
    } else if (OpensBlock(reader_, line, "*MAP_OPACITY")) {
        ReadMapBitmap(material.opacityBitmap, material.opacityLine);
    } else {
        return false;
    }
    return true;
}

// The *BITMAP of a map block (its placement is taken to be the diffuse map's).
void AseParser::ReadMapBitmap(std::string& bitmap, int& bitmapLine) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*BITMAP")) {
            bitmap = ValueScanner(reader_, line).Quoted("bitmap path");
            bitmapLine = reader_.Line();
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
}

// *NODE_VISIBILITY_TRACK { *CONTROL_FLOAT_SAMPLE {..} | *CONTROL_FLOAT_BEZIER {..} }
void AseParser::ReadVisibilityTrack(AseVisibility& track) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        bool bezier = OpensBlock(reader_, line, "*CONTROL_FLOAT_BEZIER");
        if (!bezier && !OpensBlock(reader_, line, "*CONTROL_FLOAT_SAMPLE")) {
            if (!line.empty() && line.back() == '{')
                Warn(reader_.Path(), reader_.Line(), std::string(KeyOf(line)) + " is not read (sampled and Bezier "
                                                     "visibility are); the node stays visible");
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        track = AseVisibility{{}, bezier};
        const char* key = bezier ? "*CONTROL_BEZIER_FLOAT_KEY" : "*CONTROL_FLOAT_SAMPLE";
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
