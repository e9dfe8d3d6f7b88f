// Units: parsing "number [unit]" to SI, the error messages, and exact round-trip formatting.
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "demcal/io/units.hpp"

using namespace demcal::io;

namespace {
double si(std::string_view text, Dimension d) {
  const ParsedValue p = parse_scalar(text, d);
  INFO(text << ": " << p.error);
  REQUIRE(p.value.has_value());
  return *p.value;
}
double read_back(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  REQUIRE(r.ec == std::errc());
  REQUIRE(r.ptr == s.data() + s.size());
  return v;
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("every unit of the spec converts to SI", "[units]") {
  // Decimal prefixes are applied to the decimal text, so these are exact, not merely close.
  CHECK(si("1.19 MPa", Dimension::pressure) == 1190000.0);
  CHECK(si("1.1 GPa", Dimension::pressure) == 1.1e9);
  CHECK(si("3 kPa", Dimension::pressure) == 3000.0);
  CHECK(si("7 Pa", Dimension::pressure) == 7.0);
  CHECK(si("300 mm", Dimension::length) == 0.3);
  CHECK(si("2.5 cm", Dimension::length) == 0.025);
  CHECK(si("500 um", Dimension::length) == 5e-4);
  CHECK(si("4 m", Dimension::length) == 4.0);
  CHECK(si("20 us", Dimension::time) == 2e-5);
  CHECK(si("1 ms", Dimension::time) == 1e-3);
  CHECK(si("2 s", Dimension::time) == 2.0);
  CHECK(si("0.44 g", Dimension::mass) == 0.00044);
  CHECK(si("2 kg", Dimension::mass) == 2.0);
  CHECK(si("1085 kg/m3", Dimension::density) == 1085.0);
  CHECK(si("1.12 g/cm3", Dimension::density) == 1120.0);
  CHECK(si("1500 mm/s", Dimension::velocity) == 1.5);
  CHECK(si("3 m/s", Dimension::velocity) == 3.0);
  CHECK(si("5 N", Dimension::force) == 5.0);
  CHECK(si("0.88 J/m2", Dimension::surface_energy) == 0.88);
  CHECK(si("350 mJ/m2", Dimension::surface_energy) == 0.35);
  CHECK(si("2e4 J/m3", Dimension::energy_density) == 2e4);
  CHECK(si("9.81 m/s2", Dimension::acceleration) == 9.81);
  CHECK(si("1e-8 kg m2", Dimension::inertia) == 1e-8);
  CHECK(si("1e-8 kg*m2", Dimension::inertia) == 1e-8);
  CHECK(si("2 J", Dimension::energy) == 2.0);
  // Non-decimal factors: compared with the definition, to the last bits.
  CHECK(si("18.6 deg", Dimension::angle) == Approx(18.6 * std::numbers::pi / 180).epsilon(1e-15));
  CHECK(si("1 rad", Dimension::angle) == 1.0);
  CHECK(si("60 rpm", Dimension::angular_velocity) == Approx(2 * std::numbers::pi).epsilon(1e-15));
  CHECK(si("90 deg/s", Dimension::angular_velocity) == Approx(std::numbers::pi / 2).epsilon(1e-15));
  CHECK(si("4.5 eV", Dimension::energy) == Approx(4.5 * 1.602176634e-19).epsilon(1e-15));
}

TEST_CASE("bare numbers are SI and fractions accept percent", "[units]") {
  CHECK(si("1190", Dimension::density) == 1190.0);
  CHECK(si("  -9.81  ", Dimension::acceleration) == -9.81);
  CHECK(si("+2", Dimension::length) == 2.0);
  CHECK(si("300mm", Dimension::length) == 0.3);  // the space before the unit is optional
  CHECK(si("20 %", Dimension::fraction) == 0.2);
  CHECK(si("20%", Dimension::fraction) == 0.2);
  CHECK(si("0.2", Dimension::fraction) == 0.2);
  CHECK(si("0.45", Dimension::dimensionless) == 0.45);
}

TEST_CASE("a wrong-dimension unit names the unit, its dimension and the accepted units", "[units]") {
  const ParsedValue p = parse_scalar("3 kg", Dimension::length);
  CHECK_FALSE(p.value);
  CHECK(p.error == "unit 'kg' is a mass, expected a length (m, cm, mm, um; a bare number is m)");
  CHECK(p.problem == "unit 'kg' is a mass");
  CHECK(p.expected == "a length (m, cm, mm, um; a bare number is m)");
  const ParsedValue q = parse_scalar("3 %", Dimension::length);
  CHECK(q.problem == "unit '%' is a fraction");
  const ParsedValue r = parse_scalar("10 MPa", Dimension::dimensionless);
  CHECK(r.problem == "unit 'MPa' on a dimensionless number");
  CHECK(r.expected == "a number without unit");
}

TEST_CASE("unknown units, junk and non-finite numbers are rejected", "[units]") {
  CHECK(parse_scalar("1 furlong", Dimension::length).problem == "unknown unit 'furlong'");
  CHECK(parse_scalar("1 2", Dimension::length).problem == "unknown unit '2'");
  CHECK_FALSE(parse_scalar("", Dimension::length).value);
  CHECK_FALSE(parse_scalar("mm", Dimension::length).value);
  CHECK_FALSE(parse_scalar("inf", Dimension::length).value);
  CHECK_FALSE(parse_scalar("nan m", Dimension::length).value);
  CHECK_FALSE(parse_scalar("1e999", Dimension::length).value);
  CHECK_FALSE(parse_scalar("+-1", Dimension::length).value);
  CHECK_FALSE(parse_scalar("0x10", Dimension::length).value);
  // Finite as written, infinite in SI.
  CHECK_FALSE(parse_scalar("1e308 GPa", Dimension::pressure).value);
  // A spreadsheet's decimal comma is said as such, with the number meant (and its unit).
  CHECK_FALSE(parse_scalar("0,24", Dimension::dimensionless).value);
  CHECK(parse_scalar("0,24", Dimension::dimensionless).problem == "a decimal comma: write 0.24");
  CHECK(parse_scalar("1,19 MPa", Dimension::pressure).problem == "a decimal comma: write 1.19 MPa");
  CHECK(parse_scalar("1, 2", Dimension::length).problem == "unknown unit ', 2'");  // not a decimal comma
}

TEST_CASE("vectors are three numbers and one unit", "[units]") {
  const ParsedVector v = parse_vector("0 0 300 mm", Dimension::length);
  REQUIRE(v.value);
  CHECK(*v.value == Vec3{0, 0, 0.3});
  const ParsedVector g = parse_vector(" 0\t0 -9.81 ", Dimension::acceleration);
  REQUIRE(g.value);
  CHECK(*g.value == Vec3{0, 0, -9.81});
  CHECK_FALSE(parse_vector("1 2", Dimension::length).value);
  CHECK(parse_vector("1 2 3 4", Dimension::length).problem == "'1 2 3 4' has more than three numbers");
  CHECK_FALSE(parse_vector("1,2,3", Dimension::length).value);
  CHECK_FALSE(parse_vector("1 2 nan", Dimension::length).value);
  CHECK(parse_vector("1 2 3 kg", Dimension::length).problem == "unit 'kg' is a mass");
}

TEST_CASE("unit tables: accepted units, SI names, factors", "[units]") {
  CHECK(accepted_units(Dimension::length) == "m, cm, mm, um; a bare number is m");
  CHECK(accepted_units(Dimension::angular_velocity) == "rad/s, deg/s, rpm; a bare number is rad/s");
  CHECK(accepted_units(Dimension::energy) == "J, eV; a bare number is J");
  CHECK(si_unit(Dimension::inertia) == "kg m2");
  CHECK(dimension_name(Dimension::surface_energy) == "surface energy");
  CHECK(unit_factor("kPa", Dimension::pressure) == 1e3);
  CHECK_FALSE(unit_factor("kPa", Dimension::length));
  CHECK_FALSE(unit_factor("KPA", Dimension::pressure));  // units are case-sensitive (mm vs Mm)
}

TEST_CASE("viscosity: Pa s, mPa s and Pa.s", "[units]") {
  CHECK(si("1.81e-5 Pa s", Dimension::viscosity) == 1.81e-5);
  CHECK(si("0.5 Pa.s", Dimension::viscosity) == 0.5);
  // mPa s shifts the decimal point in the text: exact, not 2.5 * 1e-3.
  CHECK(si("2.5 mPa s", Dimension::viscosity) == 0.0025);
  CHECK(si("3", Dimension::viscosity) == 3.0);  // a bare number is Pa s
  CHECK(accepted_units(Dimension::viscosity) == "Pa s, mPa s, Pa.s; a bare number is Pa s");
  CHECK(si_unit(Dimension::viscosity) == "Pa s");
  CHECK(dimension_name(Dimension::viscosity) == "viscosity");
  // A pressure is not a viscosity, and a viscosity is not a pressure.
  CHECK(parse_scalar("1 Pa", Dimension::viscosity).problem == "unit 'Pa' is a pressure");
  CHECK(parse_scalar("1 Pa s", Dimension::pressure).problem == "unit 'Pa s' is a viscosity");
  // The writer's text reads back as the same double.
  const double mu = 1.0 / 3.0 * 1e-3;
  const std::string text = format_scalar(mu, Dimension::viscosity);
  CHECK(text.substr(text.size() - 5) == " Pa s");
  CHECK(same_bits(si(text, Dimension::viscosity), mu));
}

TEST_CASE("format_number is the shortest text that reads back bit-identical", "[units]") {
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(1190) == "1190");
  CHECK(format_number(0.30000000000000004) == "0.30000000000000004");
  CHECK(format_scalar(1.19e6, Dimension::pressure) == "1190000 Pa");
  CHECK(format_scalar(0.2, Dimension::fraction) == "20 %");
  CHECK(format_vector({0, 0, -9.81}, Dimension::acceleration) == "0 0 -9.81 m/s2");
  std::mt19937_64 rng(20250101);
  for (int i = 0; i < 20000; ++i) {
    // Random bit patterns cover every exponent; skip NaN and infinities.
    const std::uint64_t bits = rng();
    double x = 0;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = format_number(x);
    REQUIRE(same_bits(read_back(s), x));
    // Shortest: with one significant digit fewer, %.*g no longer reads back as x.
    std::string mantissa;
    for (char c : s.substr(0, s.find_first_of("eE")))
      if (c >= '0' && c <= '9') mantissa += c;
    const auto first = mantissa.find_first_not_of('0');
    const auto last = mantissa.find_last_not_of('0');
    const int significant = first == std::string::npos ? 0 : static_cast<int>(last - first + 1);
    if (significant > 1) {
      char buf[400];  // %g of a double with < 17 digits fits; sized for the compiler's bound
      std::snprintf(buf, sizeof buf, "%.*g", significant - 1, x);
      INFO(s << " vs " << buf);
      CHECK_FALSE(same_bits(std::strtod(buf, nullptr), x));
    }
  }
}

TEST_CASE("percentages round-trip exactly through text", "[units]") {
  CHECK(format_percent(0.2) == "20");
  CHECK(format_percent(0.07) == "7");
  CHECK(format_percent(1e-5) == "0.001");
  CHECK(format_percent(-0.255) == "-25.5");
  CHECK(format_percent(0.30000000000000004) == "30.000000000000004");
  CHECK(*parse_percent("30").value == 0.3);
  CHECK(*parse_percent("30 %").value == 0.3);
  CHECK(*parse_percent("3e1").value == 0.3);
  CHECK_FALSE(parse_percent("30 mm").value);
  CHECK_FALSE(parse_percent("").value);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double f = i % 2 ? u(rng) : std::ldexp(u(rng), -static_cast<int>(rng() % 900));
    const std::string p = format_percent(f);
    const ParsedValue back = parse_percent(p);
    REQUIRE(back.value);
    REQUIRE(same_bits(*back.value, f));
    const ParsedValue frac = parse_scalar(format_scalar(f, Dimension::fraction), Dimension::fraction);
    REQUIRE(frac.value);
    REQUIRE(same_bits(*frac.value, f));
  }
}
