// Writes the deterministic test series (test_series.hpp) into the folder given as argument, for
// the Python (h5py) and ParaView checks of the snapshot format.
#include <cstdio>
#include <exception>

#include "io/snapshot_writer.hpp"
#include "test_series.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_test_series OUTPUT_FOLDER\n");
    return 2;
  }
  try {
    namespace t = hvisim::io::testing;
    hvisim::io::SnapshotSeries series(argv[1], t::kBodyNames, t::kMaterialNames);
    for (std::size_t frame = 0; frame < t::kFrames; ++frame) series.write(t::TestFrame(frame).view());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "write_test_series: %s\n", error.what());
    return 1;
  }
  return 0;
}
