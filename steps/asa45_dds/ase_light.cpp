// ase_light.cpp - asa35 (section 3.5): a *LIGHTOBJECT's type and *LIGHT_SETTINGS. Its node
// (asa22) gives where it is and where it points, and its tracks (asa24) move it.
#include "ase_parser.h"

namespace ase {

// A line of a *LIGHTOBJECT block; false for one that is none of its.
bool AseParser::ReadLightLine(AseFile& file, int node, const std::string& line) {
    if (file.nodes[size_t(node)].kind != "LIGHTOBJECT") return false;
    if (file.lights.empty() || file.lights.back().node != node) file.lights.emplace_back().node = node;
    AseLight& light = file.lights.back();
    if (KeyIs(line, "*LIGHT_TYPE")) {
        std::string_view rest = Trim(std::string_view(line).substr(KeyOf(line).size()));
        light.typeName = std::string(rest);
        // Omni; Target and Free are spots (with and without a target); Directional.
        if (KeyIs(rest, "Omni")) light.type = AseLight::kOmni;
        else if (KeyIs(rest, "Target") || KeyIs(rest, "Free")) light.type = AseLight::kSpot;
        else if (KeyIs(rest, "Directional") || KeyIs(rest, "TargetDirectional")) light.type = AseLight::kDirectional;
        else reader_.Fail("*LIGHT_TYPE '" + light.typeName + "' is not Omni, Target, Free or Directional");
    } else if (KeyIs(line, "*LIGHT_USELIGHT")) {
        light.on = ValueScanner(reader_, line).Int("on or off") != 0;
    } else if (OpensBlock(reader_, line, "*LIGHT_SETTINGS")) {
        ReadLightSettings(light);
    } else {
        return false;
    }
    return true;
}

// *LIGHT_SETTINGS { *TIMEVALUE 0 *LIGHT_COLOR r g b *LIGHT_INTENS i *LIGHT_HOTSPOT deg *LIGHT_FALLOFF deg .. }
void AseParser::ReadLightSettings(AseLight& light) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*LIGHT_COLOR")) {
            ValueScanner values(reader_, line);
            light.color.r = values.Float("red");
            light.color.g = values.Float("green");
            light.color.b = values.Float("blue");
        } else if (KeyIs(line, "*LIGHT_INTENS")) {
            light.intensity = ValueScanner(reader_, line).Float("intensity");
        } else if (KeyIs(line, "*LIGHT_HOTSPOT")) {
            light.hotspot = ValueScanner(reader_, line).Float("hotspot");
        } else if (KeyIs(line, "*LIGHT_FALLOFF")) {
            light.falloff = ValueScanner(reader_, line).Float("falloff");
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
}

}  // namespace ase
