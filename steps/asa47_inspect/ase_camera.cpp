// ase_camera.cpp - asa46: a *CAMERAOBJECT's type and *CAMERA_SETTINGS. Its node (asa22) gives
// where it is and where it looks, and its tracks (asa24) move it; file_camera.cpp makes the view.
#include "ase_parser.h"

#include <cstdio>

#include "common/error.h"

namespace ase {
namespace {

// The file's camera of this *CAMERAOBJECT node, made on its first line.
AseCamera& CameraOf(AseFile& file, int node) {
    if (file.cameras.empty() || file.cameras.back().node != node) {
        file.cameras.emplace_back().node = node;
        file.cameras.back().line = file.nodes[size_t(node)].line;
    }
    return file.cameras.back();
}

std::string Number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return text;
}

}  // namespace

// A line of a *CAMERAOBJECT block; false for one that is none of its.
bool AseParser::ReadCameraLine(AseFile& file, int node, const std::string& line) {
    if (file.nodes[size_t(node)].kind != "CAMERAOBJECT") return false;
    AseCamera& camera = CameraOf(file, node);
    if (KeyIs(line, "*CAMERA_TYPE")) {
        camera.typeName = std::string(Trim(std::string_view(line).substr(KeyOf(line).size())));
        if (camera.typeName != "Target" && camera.typeName != "Free")
            reader_.Fail("*CAMERA_TYPE '" + camera.typeName + "' is not Target or Free");
    } else if (OpensBlock(reader_, line, "*CAMERA_SETTINGS")) {
        ReadCameraSettings(camera);
    } else {
        return false;  // *CAMERA_ANIMATION (the settings at other times) is skipped: see the page
    }
    return true;
}

// *CAMERA_SETTINGS { *TIMEVALUE t [*CAMERA_HITHER h *CAMERA_YON y] *CAMERA_NEAR n *CAMERA_FAR f
//                    *CAMERA_FOV radians *CAMERA_TDIST d }
void AseParser::ReadCameraSettings(AseCamera& camera) {
    int depth = reader_.Depth(), yonLine = 0, farLine = 0;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*CAMERA_FOV")) {
            camera.fov = ValueScanner(reader_, line).Float("field of view");
            camera.hasFov = true;
            // Max's FOV spinner goes from a fraction of a degree to 175 degrees; a perspective needs 0 < fov < pi.
            if (!(camera.fov > 0 && camera.fov < 3.14159f))
                reader_.Fail("*CAMERA_FOV " + Number(camera.fov) + " is not a field of view between 0 and pi radians");
        } else if (KeyIs(line, "*CAMERA_HITHER")) {
            camera.hither = ValueScanner(reader_, line).Float("near clip");
        } else if (KeyIs(line, "*CAMERA_YON")) {
            camera.yon = ValueScanner(reader_, line).Float("far clip");
            yonLine = reader_.Line();
        } else if (KeyIs(line, "*CAMERA_NEAR")) {
            camera.nearRange = ValueScanner(reader_, line).Float("near range");
        } else if (KeyIs(line, "*CAMERA_FAR")) {
            camera.farRange = ValueScanner(reader_, line).Float("far range");
            farLine = reader_.Line();
        } else if (KeyIs(line, "*CAMERA_TDIST")) {
            camera.targetDistance = ValueScanner(reader_, line).Float("target distance");
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    // The clip planes, when written (Max's "Clip Manually"), make the projection: 0 < near < far.
    if ((camera.hither != 0 || camera.yon != 0) && !(camera.hither > 0 && camera.hither < camera.yon))
        throw InputError(reader_.Path(), yonLine != 0 ? yonLine : reader_.Line(),
                         "the clip planes *CAMERA_HITHER " + Number(camera.hither) + " and *CAMERA_YON " +
                             Number(camera.yon) + " are not 0 < near < far");
    if (camera.nearRange > camera.farRange)
        Warn(reader_.Path(), farLine != 0 ? farLine : reader_.Line(), "*CAMERA_NEAR is beyond *CAMERA_FAR (environment ranges; the view does not use them)");
}

// The end of a *CAMERAOBJECT: its target node, made from its second *NODE_TM (ase_hierarchy.cpp),
// and Max's default field of view for a camera that does not give one.
void AseParser::FinishCamera(AseFile& file, int node) {
    if (file.nodes[size_t(node)].kind != "CAMERAOBJECT") return;
    AseCamera& camera = CameraOf(file, node);
    if (file.nodes.back().kind == "TARGET" && int(file.nodes.size()) - 1 > node) camera.target = int(file.nodes.size()) - 1;
    const std::string& name = file.nodes[size_t(node)].name;
    if (!camera.hasFov)
        Warn(reader_.Path(), camera.line, "the camera \"" + name + "\" has no *CAMERA_FOV; Max's default, 45 degrees, is used");
    if (camera.typeName == "Target" && camera.target < 0)
        Warn(reader_.Path(), camera.line, "the Target camera \"" + name + "\" has no second *NODE_TM (its target)");
}

}  // namespace ase
