// Parsing of quantities with units into SI, and the names of dimensions used in messages.
#include <gtest/gtest.h>

#include <numbers>

#include "core/units.hpp"

namespace hvisim::units {
namespace {

void expect_quantity(std::string_view text, double value_si, Dimension dimension) {
  SCOPED_TRACE(std::string(text));
  const Quantity quantity = parse_quantity(text);
  EXPECT_NEAR(quantity.value_si, value_si, 1e-12 * std::abs(value_si));
  EXPECT_EQ(quantity.dimension, dimension) << describe(quantity.dimension);
}

std::string unit_error_message(std::string_view text) {
  try {
    parse_quantity(text);
  } catch (const UnitError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no UnitError for \"" << text << "\"";
  return {};
}

TEST(Units, Lengths) {
  expect_quantity("9.53 mm", 9.53e-3, kLength);
  expect_quantity("1.5e-3 m", 1.5e-3, kLength);
  expect_quantity("3 cm", 0.03, kLength);
  expect_quantity("2 km", 2000.0, kLength);
  expect_quantity("7 nm", 7e-9, kLength);
  expect_quantity("40 um", 40e-6, kLength);
}

TEST(Units, MicroSignAndU) {
  expect_quantity("10 us", 10e-6, kTime);
  expect_quantity("10 \u00b5s", 10e-6, kTime);  // micro sign
  expect_quantity("10 \u03bcs", 10e-6, kTime);  // Greek small mu
  expect_quantity("5 \u00b5m", 5e-6, kLength);
}

TEST(Units, TimesAndSpeeds) {
  expect_quantity("10 ns", 10e-9, kTime);
  expect_quantity("3 ms", 3e-3, kTime);
  expect_quantity("6.7 km/s", 6700.0, kSpeed);
  expect_quantity("250 m/s", 250.0, kSpeed);
  expect_quantity("6.7 mm/us", 6700.0, kSpeed);
}

TEST(Units, Angles) {
  expect_quantity("30 deg", std::numbers::pi / 6.0, kAngle);
  expect_quantity("30\u00b0", std::numbers::pi / 6.0, kAngle);
  expect_quantity("0.5 rad", 0.5, kAngle);
  expect_quantity("10 mrad", 0.01, kAngle);
}

TEST(Units, DensitiesWithExponents) {
  expect_quantity("2.7 g/cm3", 2700.0, kDensity);
  expect_quantity("2.7 g/cm^3", 2700.0, kDensity);
  expect_quantity("2.7 g/cc", 2700.0, kDensity);
  expect_quantity("2700 kg/m3", 2700.0, kDensity);
  expect_quantity("2700 kg/m^3", 2700.0, kDensity);
  expect_quantity("2700 kg*m^-3", 2700.0, kDensity);
}

TEST(Units, PressuresForcesEnergies) {
  expect_quantity("1.2 GPa", 1.2e9, kPressure);
  expect_quantity("276 MPa", 276e6, kPressure);
  expect_quantity("5 ksi", 5.0 * 6894757.293168361, kPressure);
  expect_quantity("14.7 psi", 14.7 * 6894.757293168361, kPressure);
  expect_quantity("2 bar", 2e5, kPressure);
  expect_quantity("1 Mbar", 1e11, kPressure);
  expect_quantity("1e7 N/m", 1e7, kStiffness);
  expect_quantity("3 J", 3.0, kEnergy);
  expect_quantity("3 N*m", 3.0, kEnergy);
  expect_quantity("2 kg", 2.0, kMass);
  expect_quantity("2 g", 2e-3, kMass);
  expect_quantity("9.81 m/s^2", 9.81, kLength / kTime.raised_to(2));
  expect_quantity("300 K", 300.0, kTemperature);
  expect_quantity("5 kW", 5e3, kPower);
}

TEST(Units, NumberForms) {
  expect_quantity("0.2mm", 0.2e-3, kLength);
  expect_quantity("-3 mm", -3e-3, kLength);
  expect_quantity("+3 mm", 3e-3, kLength);
  expect_quantity(".5 m", 0.5, kLength);
  expect_quantity("  4 mm  ", 4e-3, kLength);
  expect_quantity("1e-3m", 1e-3, kLength);
  expect_quantity("0.3", 0.3, kDimensionless);
}

TEST(Units, UnitAlone) {
  const Quantity unit = parse_unit("km/s");
  EXPECT_DOUBLE_EQ(unit.value_si, 1000.0);
  EXPECT_EQ(unit.dimension, kSpeed);
}

TEST(Units, UnknownUnitNamesItAndListsKnownOnes) {
  const std::string message = unit_error_message("5 mmm");
  EXPECT_NE(message.find("unknown unit 'mmm' in \"5 mmm\""), std::string::npos) << message;
  EXPECT_NE(message.find("known: m, s, g"), std::string::npos) << message;
  EXPECT_NE(unit_error_message("3 furlongs").find("'furlongs'"), std::string::npos);
  EXPECT_NE(unit_error_message("3 min").find("'min'"), std::string::npos);
}

TEST(Units, MalformedTextIsAnError) {
  EXPECT_NE(unit_error_message("fast").find("does not start with a number"), std::string::npos);
  EXPECT_NE(unit_error_message("").find("empty"), std::string::npos);
  EXPECT_NE(unit_error_message("nan m").find("does not start with a number"), std::string::npos);
  EXPECT_NE(unit_error_message("inf m").find("does not start with a number"), std::string::npos);
  EXPECT_NE(unit_error_message("1e400 m").find("out of range"), std::string::npos);
  EXPECT_NE(unit_error_message("1e308 km").find("out of range"), std::string::npos);
  EXPECT_NE(unit_error_message("5 m/").find("missing unit"), std::string::npos);
  EXPECT_NE(unit_error_message("5 m^").find("exponent"), std::string::npos);
  EXPECT_NE(unit_error_message("5 m^-").find("bad exponent '-'"), std::string::npos);
  EXPECT_NE(unit_error_message("5 km^999999999").find("bad exponent"), std::string::npos);
  EXPECT_NE(unit_error_message("5 m%").find("unexpected '%'"), std::string::npos);
  EXPECT_NE(unit_error_message("5 m m").find("unexpected 'm'"), std::string::npos);
  EXPECT_NE(unit_error_message("\xff\xfe").find("does not start with a number"), std::string::npos);
}

TEST(Units, DescribeNamesDimensionsWithExamples) {
  EXPECT_EQ(describe(kLength), "a length (m, mm, um)");
  EXPECT_EQ(describe(kSpeed), "a speed (m/s, km/s)");
  EXPECT_EQ(describe(kTime), "a time (s, us, ns)");
  EXPECT_EQ(describe(kAngle), "an angle (deg, rad)");
  EXPECT_EQ(describe(kDensity), "a density (kg/m3, g/cm3)");
  EXPECT_EQ(describe(kPressure), "a pressure (Pa, MPa, GPa)");
  EXPECT_EQ(describe(kStiffness), "a stiffness (N/m)");
  EXPECT_EQ(describe(kEnergy), "an energy (J)");
  EXPECT_EQ(describe(kMass), "a mass (kg, g)");
  EXPECT_EQ(describe(kDimensionless), "a dimensionless number");
  EXPECT_EQ(describe(kLength.raised_to(2) / kTime), "a quantity in m^2/s");
  EXPECT_EQ(dimension_name(kSpeed), "a speed");
}

TEST(Units, DimensionMismatchIsVisible) {
  const Quantity quantity = parse_quantity("5 mm");
  EXPECT_NE(quantity.dimension, kSpeed);
  EXPECT_EQ(dimension_name(quantity.dimension), "a length");
}

TEST(Units, FormatSiRoundTrips) {
  EXPECT_EQ(format_si(0.00953, kLength), "0.00953 m");
  EXPECT_EQ(format_si(6700.0, kSpeed), "6700 m/s");
  EXPECT_EQ(format_si(0.3, kDimensionless), "0.3");
  for (const double value : {0.1 + 0.2, 1.0 / 3.0, 9.53e-3, 1e-9, 6.02214076e23}) {
    for (const Dimension dimension : {kLength, kDensity, kStiffness, kPressure, kEnergy, kPower / kLength}) {
      const Quantity parsed = parse_quantity(format_si(value, dimension));
      EXPECT_EQ(parsed.value_si, value) << format_si(value, dimension);
      EXPECT_EQ(parsed.dimension, dimension) << format_si(value, dimension);
    }
  }
}

}  // namespace
}  // namespace hvisim::units
