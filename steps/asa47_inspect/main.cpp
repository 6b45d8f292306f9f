// asa47_inspect - a look inside the render arrays: --print-surfaces prints each surface's vertex
// and triangle counts, --print-vertices SURFACE its vertices in the file's axes (inspect_arrays.cpp),
// exactly what the step uploads.
//
//   asa47_inspect MODEL.ASE [--print-surfaces] [--print-vertices SURFACE] [--camera NAME] [--print-...] [--headless] ...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "animation.h"
#include "ase_data.h"
#include "binary_format.h"
#include "dds.h"
#include "file_camera.h"
#include "instance.h"
#include "common/app.h"
#include "common/gl.h"
#include "common/options.h"
#include "inspect.h"
#include "model.h"

namespace {

class ModelViewer : public ase::Lesson {
public:
    // --- Commands that only print -----------------------------------------------
    bool RunCommand(ase::Context& context, int& exitCode) override {
        if (context.HasOption("--write")) {
            // asa37 (section 3.7): the model, read from either kind of file, written as the binary one.
            ase::AseFile file = ase::LoadModelFile(context.ModelPath());
            if (file.textSource.empty()) file.textSource = context.ModelPath();
            std::string out = context.Option("--write");
            std::uint64_t bytes = ase::binary::WriteBinaryFile(file, out);
            std::printf("wrote %s (%llu bytes)\n", out.c_str(), static_cast<unsigned long long>(bytes));
        } else if (context.HasOption("--print-tm")) {
            ase::PrintMatrices(ase::LoadModelFile(context.ModelPath()));
        } else if (context.HasOption("--print-scene")) {
            ase::PrintScene(ase::LoadModelFile(context.ModelPath()).scene, context.Options());
        } else if (context.HasOption("--print-tracks")) {
            ase::PrintTracks(ase::LoadModelFile(context.ModelPath()));
        } else if (context.HasOption("--print-materials")) {
            ase::PrintMaterials(ase::LoadModelFile(context.ModelPath()));
        } else if (context.HasOption("--compare-normals")) {
            exitCode = ase::CompareNormals(ase::LoadModelFile(context.ModelPath()));
            return true;
        } else if (context.HasOption("--print-cameras")) {
            ase::PrintCameras(ase::LoadModelFile(context.ModelPath()), context.Options().frame.value_or(0));
        } else if (context.HasOption("--print-lights")) {
            ase::PrintLights(ase::LoadModelFile(context.ModelPath()));
        } else if (context.HasOption("--check")) {
            exitCode = ase::CheckAgainstFile(ase::LoadModelFile(context.ModelPath()), stdout);
            return true;
        } else if (context.HasOption("--print-surfaces")) {
            ase::PrintSurfaces(ase::LoadModelFile(context.ModelPath()));  // asa47
        } else if (context.HasOption("--print-vertices")) {
            ase::PrintVertices(ase::LoadModelFile(context.ModelPath()), context.Option("--print-vertices"));
        } else if (context.HasOption("--print-world")) {
            std::string text = context.Option("--print-world");
            std::optional<double> frame = ase::ToNumber(text);
            if (!frame) throw ase::UsageError("--print-world wants a frame number, not '" + text + "'");
            ase::PrintWorlds(ase::LoadModelFile(context.ModelPath()), *frame, stdout);
        } else {
            return false;
        }
        exitCode = 0;
        return true;
    }

    // --- Init: the creation function loads the model --------------------------
    void Init(ase::Context& context) override {
        ase::DdsTexture::forceDecode = context.HasOption("--decode-dds");  // asa45
        // asa36 (section 3.6): the original loaded once, shown as a crowd of instances (one by default).
        ase::CrowdOptions crowd;
        if (context.HasOption("--instances")) {
            std::optional<double> count = ase::ToNumber(context.Option("--instances"));
            if (!count || *count < 1 || *count > 100000 || *count != int(*count))
                throw ase::UsageError("--instances wants a whole number from 1 to 100000, not '" + context.Option("--instances") + "'");
            crowd.count = int(*count);
        }
        crowd.instanced = !context.HasOption("--per-instance");
        crowd.phaseZero = context.HasOption("--phase-zero");
        auto model = std::make_unique<ase::Crowd>(crowd);
        model->Create(context.ModelPath());
        crowd_ = model.get();
        vertexColors_ = context.HasOption("--vertex-colors");  // asa32
        flat_ = context.HasOption("--flat");                    // asa33
        model_ = std::move(model);
        if (context.HasOption("--camera")) camera_ = ase::FindCamera(crowd_->Original().File(), context.Option("--camera"));
        context.SetSceneBounds(model_->BoundsMin(), model_->BoundsMax());
        // asa23 (section 2.2): the driver's clock runs over the scene's frames.
        context.SetTimeline(model_->SceneTimeline());
    }

    // --- FrameMove and Render: passed on to the model --------------------------
    void FrameMove(double seconds) override { model_->FrameMove(seconds); }
    void Render(const ase::Frame& orbit) override {
        ase::Frame frame = orbit;
        if (camera_ >= 0) {
            // asa46: the view from the file's camera, its node posed like the first instance's.
            const ase::AseCamera& camera = crowd_->Original().File().cameras[size_t(camera_)];
            const ase::AseInstance& first = crowd_->Instances().front();
            GLint viewport[4];
            glGetIntegerv(GL_VIEWPORT, viewport);  // the window's size: its aspect gives the vertical fov
            float aspect = float(viewport[2]) / float(std::max(viewport[3], 1));
            ase::CameraView view = ase::ViewFromCamera(camera, first.Placement() * first.Pose()[size_t(camera.node)], aspect,
                                                       model_->BoundsMin(), model_->BoundsMax());
            frame.view = view.view, frame.projection = view.projection, frame.eye = view.eye;
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  // the framework's grid is the orbit camera's
        }
        renderer_.showVertexColors = vertexColors_;
        renderer_.flatShading = flat_;
        renderer_.BeginScene(frame);
        model_->Render(renderer_);
        renderer_.EndScene();
    }
    // asa33: key N switches between the lit shading and the flat one of the earlier steps.
    void OnKey(char key) override {
        if (key == 'N') flat_ = !flat_;
        // asa46: key C, the file's cameras one after the other, then the orbit camera again.
        if (key == 'C') camera_ = camera_ + 1 < int(crowd_->Original().File().cameras.size()) ? camera_ + 1 : -1;
    }

    // --- Destroy ---------------------------------------------------------------
    void Destroy() override {
        if (crowd_ != nullptr) crowd_->PrintGpuSummary();  // asa36: what the crowd cost on the GPU
        crowd_ = nullptr;
        model_.reset();
        renderer_.Release();  // the shaders, while the GL context still exists
    }

private:
    std::unique_ptr<ase::IModel> model_;
    ase::Renderer renderer_;
    ase::Crowd* crowd_ = nullptr;  // model_, as the crowd it is
    bool vertexColors_ = false;
    bool flat_ = false;
    int camera_ = -1;  // asa46: the file's camera looked through (-1: the orbit camera)
};

}  // namespace

int main(int argc, char** argv) {
    ModelViewer lesson;
    ase::StepInfo step{ASE_STEP_NAME, "asa00_robot_arm.ASE", {{"--print-tm", "", "print each node's matrix and exit"},
                                                              {"--print-scene", "", "print the scene's timing and exit"},
                                                              {"--print-tracks", "", "summarise each node's tracks and exit"},
                                                              {"--check", "", "prove the pose at the first frame against the file; exit 0 or 1"},
                                                              {"--print-world", "FRAME", "print each node's world matrix at FRAME and exit"},
                                                              {"--write", "FILE.asb", "write the model as a binary file and exit"},
                                                              {"--instances", "N", "show N instances of the model on a grid, each at its own phase"},
                                                              {"--per-instance", "", "draw each instance with its own draws (not instanced)"},
                                                              {"--phase-zero", "", "every instance at the same phase"},
                                                              {"--print-materials", "", "print every material and sub-material and the faces that use each; exit"},
                                                              {"--vertex-colors", "", "show the vertex colours instead of the materials"},
                                                              {"--flat", "", "flat shading, as before asa33 (section 3.3) (key N in the window)"},
                                                              {"--compare-normals", "", "compare the file's normals with the smoothing groups'; exit 0 or 1"},
                                                              {"--print-lights", "", "print the file's lights and exit"},
                                                              {"--decode-dds", "", "decode DDS textures to RGBA even where the GPU reads DXT"},
                                                              {"--camera", "NAME", "look through the file's camera NAME (key C)"},
                                                              {"--print-cameras", "", "print the file's cameras (at --frame) and exit"},
                                                              {"--print-surfaces", "", "print each surface's vertex and triangle counts and exit"},
                                                              {"--print-vertices", "SURFACE", "print a surface's vertices in the file's axes and exit"}}};
    step.keys = {{'N', "lit or flat shading (asa33, section 3.3)"}, {'C', "the file's cameras, then the orbit camera"}};
    step.timeline = true;  // asa23 (section 2.2): the scene has frames
    return ase::RunViewer(argc, argv, step, lesson);
}
