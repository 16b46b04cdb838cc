#include "eikon/engine/stopwatch.hpp"

#include <catch2/catch.hpp>

#include <thread>

using namespace eikon;

TEST_CASE("Stopwatch: readings grow from zero, and restart() begins again", "[engine][stopwatch]") {
  engine::Stopwatch watch;
  const double first = watch.seconds();
  CHECK(first >= 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double later = watch.seconds();
  CHECK(later >= 0.019);  // sleep_for waits at least as long as asked
  CHECK(later >= first);
  watch.restart();
  CHECK(watch.seconds() < later);
}
