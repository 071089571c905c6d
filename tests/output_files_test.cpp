// Output files: temporaries that follow no planted link, write errors that give the system's
// reason, stale temporaries of dead processes removed, and a run's files published as one set.
#include "io/atomic_file.h"
#include "io/run_output_folder.h"
#include "scene_fixtures.h"
#include "simulate/simulation.h"

#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace plenoscene;
using namespace plenoscene::test;
namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The id of a process that has exited (and been reaped).
pid_t deadProcessId() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("Atomic file: a link planted at a temporary's name is never followed", "[output]") {
  // Reference: the victim's bytes before the write. The name <final>.tmp-<pid> is where an
  // attacker who knows the process id would plant a link.
  const TempDirectory dir;
  const fs::path victim = dir.write("victim.txt", "keep me");
  const fs::path target = dir.path() / "out.csv";
  fs::create_symlink(victim, target.string() + ".tmp-" + std::to_string(::getpid()));
  writeTextFileAtomically(target.string(), "a,b\n1,2\n");
  CHECK(contents(victim) == "keep me");
  CHECK(contents(target) == "a,b\n1,2\n");
  CHECK_FALSE(fs::is_symlink(target));
  const AtomicFile file((dir.path() / "other.txt").string());
  CHECK(fs::is_regular_file(fs::symlink_status(file.temporaryPath())));
  CHECK_THAT(file.temporaryPath(), Catch::Matches(".*/other\\.txt\\.tmp-[0-9]+-[0-9a-f]{16}"));
}

TEST_CASE("Atomic file: a failed write names the file and the system's reason", "[output]") {
  // Reference: /dev/full, whose writes fail with ENOSPC ("No space left on device").
  std::ofstream out("/dev/full", std::ios::binary);
  REQUIRE(out);
  out << std::string(1 << 16, 'x');
  out.flush();
  REQUIRE_FALSE(out);
  const std::string message = writeFailure("/dev/full").what();
  CHECK_THAT(message, Catch::Contains("cannot write /dev/full") && Catch::Contains("No space left on device"));
}

TEST_CASE("Atomic file: temporaries of dead processes are removed, a live one's and foreign files kept", "[output]") {
  const TempDirectory dir;
  const std::string dead = "facets.ply.tmp-" + std::to_string(deadProcessId()) + "-0123456789abcdef";
  const std::string live = "report.json.tmp-" + std::to_string(::getpid()) + "-0123456789abcdef";
  const std::string deadFolder = ".plenoscene-run.tmp-" + std::to_string(deadProcessId()) + "-00000000000000aa";
  for (const std::string& name : {dead, live, std::string("notes.tmp-1"), std::string("data.tmp-99-x")}) {
    dir.write(name, "x");
  }
  fs::create_directory(dir.path() / deadFolder);
  dir.write(deadFolder + "/facets.ply", "half");
  removeStaleTemporaries(dir.path().string());
  CHECK_FALSE(fs::exists(dir.path() / dead));
  CHECK_FALSE(fs::exists(dir.path() / deadFolder));
  CHECK(fs::exists(dir.path() / live));
  CHECK(fs::exists(dir.path() / "notes.tmp-1"));
  CHECK(fs::exists(dir.path() / "data.tmp-99-x"));
}

TEST_CASE("Run output folder: one set replaces the last, the user's files stay, a failure publishes nothing",
          "[output]") {
  const TempDirectory dir;
  const fs::path out = dir.path() / "run";
  const std::vector<std::string> owned{"facets.ply", "previews/", "lightfield.vdb", "report.json"};
  {  // run A: facets, a store, two previews, the report
    RunOutputFolder a(out.string(), owned, "report.json");
    writeTextFileAtomically(a.staged("facets.ply"), "A");
    writeTextFileAtomically(a.staged("lightfield.vdb"), "A");
    fs::create_directory(a.staged("previews"));
    writeTextFileAtomically(a.staged("previews") + "/top.png", "A");
    writeTextFileAtomically(a.staged("previews") + "/view_1.png", "A");
    writeTextFileAtomically(a.staged("report.json"), "A");
    a.publish();
  }
  std::ofstream(out / "notes.txt") << "mine";
  {  // run B fails before publishing: nothing changes
    RunOutputFolder b(out.string(), owned, "report.json");
    writeTextFileAtomically(b.staged("facets.ply"), "B");
  }
  CHECK(contents(out / "facets.ply") == "A");
  {  // run C: no store, one preview
    RunOutputFolder c(out.string(), owned, "report.json");
    writeTextFileAtomically(c.staged("facets.ply"), "C");
    fs::create_directory(c.staged("previews"));
    writeTextFileAtomically(c.staged("previews") + "/top.png", "C");
    writeTextFileAtomically(c.staged("report.json"), "C");
    c.publish();
  }
  CHECK(contents(out / "facets.ply") == "C");
  CHECK(contents(out / "report.json") == "C");
  CHECK(contents(out / "previews/top.png") == "C");
  CHECK_FALSE(fs::exists(out / "previews/view_1.png"));  // run A's picture went with its set
  CHECK_FALSE(fs::exists(out / "lightfield.vdb"));       // so did its store
  CHECK(contents(out / "notes.txt") == "mine");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{".plenoscene.lock", "facets.ply", "notes.txt", "previews", "report.json"});
}

TEST_CASE("Run output folder: a move that fails puts the earlier set back", "[output]") {
  const TempDirectory dir;
  const fs::path out = dir.path() / "run";
  const std::vector<std::string> owned{"facets.ply", "report.json"};
  {
    RunOutputFolder a(out.string(), owned, "report.json");
    writeTextFileAtomically(a.staged("facets.ply"), "A");
    writeTextFileAtomically(a.staged("report.json"), "A");
    a.publish();
  }
  fs::create_directories(out / "extra" / "user");  // a folder of the user's where the new set has a file
  RunOutputFolder b(out.string(), owned, "report.json");
  writeTextFileAtomically(b.staged("facets.ply"), "B");
  writeTextFileAtomically(b.staged("extra"), "B");
  writeTextFileAtomically(b.staged("report.json"), "B");
  CHECK_THROWS_WITH(b.publish(), Catch::Contains("cannot move"));
  CHECK(contents(out / "facets.ply") == "A");
  CHECK(contents(out / "report.json") == "A");
  CHECK(fs::is_directory(out / "extra" / "user"));
}

TEST_CASE("Run output folder: a second writer is refused while the first holds the folder", "[output]") {
  const TempDirectory dir;
  const RunOutputFolder first((dir.path() / "run").string(), {"report.json"}, "report.json");
  CHECK_THROWS_WITH(RunOutputFolder((dir.path() / "run").string(), {"report.json"}, "report.json"),
                    Catch::Contains("another plenoscene run is writing into this folder"));
}

TEST_CASE("Simulate: a folder of the user's in the way of an output stops the run before it computes",
          "[output]") {
  // A folder named report.json is never replaced: the run fails at once, and the earlier
  // run's files and the user's folder are what remains.
  const TempDirectory dir;
  json scene = baseScene();
  scene["geometry"].push_back(rectangle(2, 2, 8));
  const fs::path scenePath = dir.write("scene.json", scene.dump());
  const fs::path out = dir.path() / "run";
  runSimulate(scenePath.string(), out.string(), SimulateOptions{false, false});
  const std::string facets = contents(out / "facets.ply"), store = contents(out / "lightfield.vdb");
  scene["geometry"][0]["facets"] = 32;
  dir.write("scene.json", scene.dump());
  fs::remove(out / "report.json");
  fs::create_directories(out / "report.json" / "user");
  CHECK_THROWS_WITH(runSimulate(scenePath.string(), out.string(), SimulateOptions{false, false}),
                    Catch::Contains("report.json: this entry is in the way"));
  CHECK(contents(out / "facets.ply") == facets);
  CHECK(contents(out / "lightfield.vdb") == store);
  CHECK(fs::is_directory(out / "report.json" / "user"));
  for (const auto& e : fs::directory_iterator(out)) CHECK_THAT(e.path().string(), !Catch::Contains(".tmp-"));
}
