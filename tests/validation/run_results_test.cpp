// What the validation cases read from a run's analysis.json: velocities along the shot line.
#include "validation/run_results.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hvisim::validation {
namespace {

nlohmann::json analysis(double obliquity_rad) {
  return {{"impact", {{"obliquity_rad", obliquity_rad}}},
          {"projectile", {{"residual_velocity_vector_m_s", {300.0, 0.0, 400.0}}}},
          {"debris_cloud",
           {{"projectile", {{"com_velocity_m_s", {0.0, 5.0, 3900.0}}}},
            {"all", {{"com_velocity_m_s", {30.0, 0.0, 40.0}}}}}}};
}

TEST(RunResults, VelocitiesAreTakenAlongTheShotLine) {
  const nlohmann::json normal = analysis(0.0);
  EXPECT_EQ(residual_velocity_along_shot_m_per_s(normal), 400.0);
  EXPECT_EQ(cloud_velocity_along_shot_m_per_s(normal, "projectile"), 3900.0);  // y is across the shot
  // At an obliquity theta the shot line is (sin theta, 0, cos theta).
  const double theta = std::atan2(3.0, 4.0);  // (300, 0, 400) lies on it
  EXPECT_NEAR(*residual_velocity_along_shot_m_per_s(analysis(theta)), 500.0, 1e-9);
  EXPECT_NEAR(*cloud_velocity_along_shot_m_per_s(analysis(theta), "all"), 50.0, 1e-9);
}

TEST(RunResults, AMissingPartHasNoVelocity) {
  EXPECT_FALSE(cloud_velocity_along_shot_m_per_s(analysis(0.0), "bumper"));
  EXPECT_FALSE(cloud_velocity_along_shot_m_per_s(nlohmann::json::object(), "projectile"));
  EXPECT_FALSE(residual_velocity_along_shot_m_per_s(nlohmann::json::object()));
  nlohmann::json short_vector = analysis(0.0);
  short_vector["debris_cloud"]["projectile"]["com_velocity_m_s"] = {1.0, 2.0};
  EXPECT_FALSE(cloud_velocity_along_shot_m_per_s(short_vector, "projectile"));
}

}  // namespace
}  // namespace hvisim::validation
