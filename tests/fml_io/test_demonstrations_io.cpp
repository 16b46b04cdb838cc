#include "eikon/fml_io/demonstrations_io.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace eikon;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = (std::filesystem::temp_directory_path() / ("eikon_test_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("demonstration files: CSV demonstrations group rows by demo label", "[fml_io][demonstrations]") {
  const auto path = writeTemp("demos_ok.csv", "demo,t,x,y\n0,0,1,2\n0,0.1,1.5,2.5\nb,0,3,4\n0,0.2,2,3\nb,0.5,0,0\n");
  const fml_io::DemoSet set = fml_io::readDemonstrationsCsv(path);
  REQUIRE(set.dims == 2);
  REQUIRE(set.names == std::vector<std::string>{"x", "y"});
  REQUIRE(set.demos.size() == 2);
  REQUIRE(set.demos[0].points.size() == 3);
  REQUIRE(set.demos[0].points[2] == std::vector<double>{2, 3});
  REQUIRE(set.demos[1].times == std::vector<double>{0, 0.5});
  const auto experience = fml_io::toExperience<2>(set);
  REQUIRE(experience.goal()[0] == Approx(1.0));
  REQUIRE_THROWS_WITH(fml_io::toExperience<3>(set), Catch::Contains("2-D, expected 3-D"));
}

TEST_CASE("demonstration files: malformed CSV files are rejected with the file and line", "[fml_io][demonstrations]") {
  using Catch::Contains;
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e1.csv", "")), Contains("empty file"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e2.csv", "id,time,x,y\n0,0,1,2\n")), Contains("header must be demo,t"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e3.csv", "demo,t,x,y\n0,0,1\n")), Contains("e3.csv:2: 3 fields"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e4.csv", "demo,t,x,y\n0,0,1,abc\n")), Contains("'abc' is not a number"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e5.csv", "demo,t,x,y\n0,0,1,nan\n")), Contains("not finite"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e6.csv", "demo,t,x,y\n")), Contains("no demonstration rows"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e7.csv", "demo,t,a,b,c,d,e\n0,0,1,2,3,4,5\n")),
                      Contains("eikon learns in 2 to 4"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv("/nonexistent/demos.csv"), Contains("cannot open /nonexistent/demos.csv"));
  // The command line's number syntax: hexadecimal is not a number (strtod read 0x10 as 16).
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(writeTemp("e9.csv", "demo,t,x,y\n0,0,0x10,0\n")),
                      Contains("e9.csv:2: '0x10' is not a number"));
  // Not a regular file: refused before it is opened (a FIFO would block, /dev/zero never end).
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv("/dev/zero"), Contains("it is a character device, not a regular file"));
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsCsv(std::filesystem::temp_directory_path().string()),
                      Contains("it is a directory"));
  // Time going backwards is caught when the demonstrations are validated.
  const auto back = fml_io::readDemonstrationsCsv(writeTemp("e8.csv", "demo,t,x,y\n0,1,0,0\n0,0.5,1,1\n"));
  REQUIRE_THROWS_WITH(fml_io::toExperience<2>(back), Contains("goes back in time"));
}

TEST_CASE("demonstration files: .mat files are read with libmatio, bad ones rejected", "[fml_io][demonstrations]") {
  REQUIRE_THROWS_AS(fml_io::readDemonstrationsMat(writeTemp("not_a.mat", "this is not a MATLAB file\n")), IoError);
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsMat("/nonexistent/x.mat"), Catch::Contains("cannot open"));
}

TEST_CASE("demonstration files: a .mat struct without fields or members is rejected, not dereferenced", "[fml_io][demonstrations][errors]") {
  // Found by tests/fuzz/fuzz_demos_mat: a cell holding a struct whose field table libmatio left
  // empty; Mat_VarGetStructFieldByName dereferenced it (SEGV at address 0).
  std::string header = "MATLAB 5.0 MAT-file";
  header.resize(124, ' ');
  header += std::string("\x00\x01IM", 4);
  const std::string variable(
      "\x0f\x00\x00\x00\x8a\x00\x00\x00\x78\x9c\xe3\x63\x60\x60\x48\x60\x62\x60\x60\x03"
      "\xd2\x1c\x40\xcc\xc8\x00\x01\xac\x48\x7c\x26\x28\x0d\x12\x4b\x49\xcd\xcd\x2f\x06"
      "\xd2\x7c\x40\x2c\xc0\x88\xd0\xc7\x84\x45\x1f\x23\x8a\x79\x2c\x40\x08\xe1\x83\xe4"
      "\x0b\x80\xa6\x8b\x00\x94\xc9\x03\xa5\x89\x0f\x27\x5a\x85\x0b\x00\x70\x99\x1f\x05",
      80);
  const auto path = writeTemp("struct_without_fields.mat", header + variable);
  REQUIRE_THROWS_WITH(fml_io::readDemonstrationsMat(path), Catch::Contains("demos{1} has no field 'pos'"));
}

TEST_CASE("demonstration files: start points and point syntax", "[fml_io][demonstrations]") {
  std::vector<std::string> names;
  const auto rows = fml_io::readPointsCsv(writeTemp("starts.csv", "x,y\n1,2\n-3.5,4e1\n"), &names);
  REQUIRE(names == std::vector<std::string>{"x", "y"});
  REQUIRE(rows == std::vector<std::vector<double>>{{1, 2}, {-3.5, 40}});
  REQUIRE_THROWS_WITH(fml_io::readPointsCsv(writeTemp("s2.csv", "1,2\n3,4\n")), Catch::Contains("name the coordinates"));
  REQUIRE_THROWS_WITH(fml_io::parsePoint("1,x", "--from"), Catch::Contains("'x' is not a number"));
}
