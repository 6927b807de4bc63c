// Physical quantities written as text with a unit ("9.53 mm", "6.7 km/s", "2.7 g/cm3"), converted to SI.
//
// A unit expression is a product or quotient of units, each with an optional SI prefix and an
// integer exponent: "kg/m3", "kg/m^3", "m/s^2", "N/m", "mm/us". Angles are a dimension of their
// own, so that an angle is never mistaken for a plain number.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace hvisim::units {

// Exponents of the base dimensions.
struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  int angle = 0;
  int temperature = 0;

  friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
  friend constexpr Dimension operator*(const Dimension& a, const Dimension& b) {
    return {a.length + b.length, a.mass + b.mass, a.time + b.time, a.angle + b.angle,
            a.temperature + b.temperature};
  }
  friend constexpr Dimension operator/(const Dimension& a, const Dimension& b) {
    return {a.length - b.length, a.mass - b.mass, a.time - b.time, a.angle - b.angle,
            a.temperature - b.temperature};
  }
  constexpr Dimension raised_to(int exponent) const {
    return {length * exponent, mass * exponent, time * exponent, angle * exponent, temperature * exponent};
  }
};

inline constexpr Dimension kDimensionless{};
inline constexpr Dimension kLength{.length = 1};
inline constexpr Dimension kMass{.mass = 1};
inline constexpr Dimension kTime{.time = 1};
inline constexpr Dimension kAngle{.angle = 1};
inline constexpr Dimension kTemperature{.temperature = 1};
inline constexpr Dimension kSpeed = kLength / kTime;
inline constexpr Dimension kDensity = kMass / kLength.raised_to(3);
inline constexpr Dimension kForce = kMass * kLength / kTime.raised_to(2);
inline constexpr Dimension kPressure = kForce / kLength.raised_to(2);
inline constexpr Dimension kStiffness = kForce / kLength;
inline constexpr Dimension kEnergy = kForce * kLength;
inline constexpr Dimension kPower = kEnergy / kTime;

// (Not "si_value": glibc's <signal.h> defines that name as a macro.)
struct Quantity {
  double value_si = 0.0;
  Dimension dimension;
};

// Thrown for text that is not a number followed by a known unit.
class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "9.53 mm" -> {0.00953, kLength}. The space is optional ("0.2mm"); a number alone is dimensionless.
Quantity parse_quantity(std::string_view text);

// "km/s" -> {1000, kSpeed}: the SI value of one of this unit.
Quantity parse_unit(std::string_view unit_expression);

// "a length", "a speed", ... or "a quantity in kg*m^2/s^3" for dimensions without a name.
std::string dimension_name(Dimension dimension);

// dimension_name() with example units: "a length (m, mm, um)".
std::string describe(Dimension dimension);

// The SI unit that values of this dimension are stored in: "m", "m/s", "kg/m3", "" if dimensionless.
std::string si_unit(Dimension dimension);

// "0.00953 m": the shortest text that parses back to the same double, then the SI unit.
std::string format_si(double value_si, Dimension dimension);

}  // namespace hvisim::units
