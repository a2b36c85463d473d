// Measures what recording a video costs a motion: the same reward program from the same state
// with the same MPC seed, run without a video and with one at --fps frames per simulated second,
// alternating, --repeats times each. Prints each run's wall time and the ratio of the medians.
//
//   ./build/video_cost [--scene cabinet] [--program TEXT] [--fps 10] [--repeats 3] [--threads 1]
//
// One planner thread by default, so both runs do the same planning work and the difference is
// the video's: rendering, handing frames to ffmpeg, and ffmpeg's encoding on the other core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "replan/control/motion_controller.h"
#include "replan/sim/scene.h"
#include "replan/sim/video_recorder.h"
#include "replan/sim/world.h"

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_name = "cabinet";
  std::string program =
      "minimize_l2_distance_reward(\"palm\", \"wooden_cabinet_right_handle\")\n"
      "set_joint_fraction_reward(\"wooden_cabinet_right_door\", 1, primary_reward=True)\n";
  double fps = 10;
  int repeats = 3, threads = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scene")) scene_name = argv[i + 1];
    if (!std::strcmp(argv[i], "--program")) program = argv[i + 1];
    if (!std::strcmp(argv[i], "--fps")) fps = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
  }
  auto scene = replan::Scene::Load(scene_name);
  replan::MotionSettings settings;
  settings.sampling.num_threads = threads;
  settings.sampling.seed = 1;
  const std::string video = (std::filesystem::temp_directory_path() / "replan_video_cost.mp4").string();
  std::vector<double> plain, recorded;
  double render_s = 0;
  int frames = 0;
  for (int r = 0; r < repeats; ++r) {
    for (const bool with_video : {false, true}) {
      replan::World world(*scene);
      replan::MotionController controller(world, settings);
      std::unique_ptr<replan::VideoRecorder> recorder;
      replan::FrameFn frame;
      const auto start = std::chrono::steady_clock::now();
      if (with_video) {
        recorder = std::make_unique<replan::VideoRecorder>(
            world, video, scene->scene_camera(), settings.physics_steps_per_control * world.model()->opt.timestep,
            fps);
        frame = [&recorder](const replan::World& w) { recorder->OnControlStep(w); };
      }
      const replan::MotionResult result = controller.Run(program, {}, frame);
      if (recorder) recorder->Close();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      (with_video ? recorded : plain).push_back(wall);
      if (recorder) render_s += recorder->render_s(), frames += recorder->frames();
      std::printf("run %d %-10s %s after %d control steps, %.2f s simulated, %.2f s wall\n", r,
                  with_video ? "video" : "no video", result.success ? "success" : "failure",
                  result.control_steps, result.sim_time_s, wall);
      std::fflush(stdout);
    }
  }
  const double a = Median(plain), b = Median(recorded);
  std::printf("median wall: %.2f s without video, %.2f s with video at %.1f fps: ratio %.3f "
              "(+%.1f %%); frames %.0f per run, rendering and writing %.2f s per run (%.1f %% of the run)\n",
              a, b, fps, b / a, 100 * (b / a - 1), static_cast<double>(frames) / repeats, render_s / repeats,
              100 * render_s / repeats / b);
  std::filesystem::remove(video);
  return 0;
}
