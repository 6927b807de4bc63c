#include "scenario/scenario.hpp"
