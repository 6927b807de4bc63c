#include "io/snapshot_writer.hpp"
