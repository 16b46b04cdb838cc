// A planner that learns from a LASA .mat file and saves the model (first
// process), then loads it and reproduces from the demonstrations' starts
// (second process), through the installed eikon::fml_io alone.
//   consumer_fml_io learn FILE.mat MODEL_DIR
//   consumer_fml_io load  FILE.mat MODEL_DIR   exit 0 iff every start reaches the goal
#include <eikon/error.hpp>
#include <eikon/fml/workspace.hpp>
#include <eikon/fml_io/demonstrations_io.hpp>
#include <eikon/fml_io/model_io.hpp>

#include <cstdio>
#include <string>

namespace {

int learn(const std::string& demos, const std::string& dir) {
  const auto experience = eikon::fml_io::readDemonstrations<2>(demos);
  eikon::fml::WorkspaceSpec<2> spec;
  spec.cells = eikon::engine::Coord<2>{250, 185};
  const auto model = eikon::fml::FmlModel<2>::learn(experience, eikon::fml::makeWorkspace<2>(experience.bounds(), spec));
  eikon::fml_io::saveModel(model, dir, {"x", "y"});
  std::printf("learned %zu demonstrations, saved to %s\n", experience.size(), dir.c_str());
  return 0;
}

int load(const std::string& demos, const std::string& dir) {
  const auto stored = eikon::fml_io::loadModel<2>(dir);
  const auto experience = eikon::fml_io::readDemonstrations<2>(demos);
  std::size_t reached = 0;
  for (const auto& d : experience.demonstrations()) {
    const auto r = stored.model.reproduce(d.points.front());
    reached += r.reached() && r.path.back() == stored.model.goal() ? 1 : 0;
  }
  std::printf("loaded %s: %zu of %zu demonstration starts reached the goal\n", dir.c_str(), reached, experience.size());
  return reached == experience.size() && reached > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc == 4 ? argv[1] : "";
  if (mode != "learn" && mode != "load") {
    std::fprintf(stderr, "usage: consumer_fml_io learn|load FILE.mat MODEL_DIR\n");
    return 2;
  }
  try {
    return mode == "learn" ? learn(argv[2], argv[3]) : load(argv[2], argv[3]);
  } catch (const eikon::Error& e) {
    std::fprintf(stderr, "consumer_fml_io: %s\n", e.what());
    return 1;
  }
}
