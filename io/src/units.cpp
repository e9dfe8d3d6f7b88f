// Units: a fixed table of {spelling, dimension, factor to SI}. A value is parsed with
// std::from_chars (locale-independent, correctly rounded) and written with std::to_chars' shortest
// round-trip form, so the text a writer produces reads back as the very same double.
#include "demcal/io/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace demcal::io {

namespace {

struct UnitRow {
  std::string_view name;
  Dimension dimension;
  double factor;  ///< SI value of 1 unit
  /// When factor is 10^pow10 the conversion shifts the decimal point in the text instead of
  /// multiplying, so "1.19 MPa" is exactly the double nearest 1190000 (1.19 * 1e6 is not).
  int pow10 = 0;
  bool decimal = false;
};

constexpr double kPi = std::numbers::pi;

// The order within a dimension is the order accepted_units() lists them in.
constexpr UnitRow kUnits[] = {
    {"%", Dimension::fraction, 0.01, -2, true},
    {"m", Dimension::length, 1.0, 0, true},
    {"cm", Dimension::length, 1e-2, -2, true},
    {"mm", Dimension::length, 1e-3, -3, true},
    {"um", Dimension::length, 1e-6, -6, true},
    {"s", Dimension::time, 1.0, 0, true},
    {"ms", Dimension::time, 1e-3, -3, true},
    {"us", Dimension::time, 1e-6, -6, true},
    {"kg", Dimension::mass, 1.0, 0, true},
    {"g", Dimension::mass, 1e-3, -3, true},
    {"Pa", Dimension::pressure, 1.0, 0, true},
    {"kPa", Dimension::pressure, 1e3, 3, true},
    {"MPa", Dimension::pressure, 1e6, 6, true},
    {"GPa", Dimension::pressure, 1e9, 9, true},
    {"kg/m3", Dimension::density, 1.0, 0, true},
    {"g/cm3", Dimension::density, 1e3, 3, true},
    {"rad", Dimension::angle, 1.0, 0, true},
    {"deg", Dimension::angle, kPi / 180.0},
    {"m/s", Dimension::velocity, 1.0, 0, true},
    {"mm/s", Dimension::velocity, 1e-3, -3, true},
    {"rad/s", Dimension::angular_velocity, 1.0, 0, true},
    {"deg/s", Dimension::angular_velocity, kPi / 180.0},
    {"rpm", Dimension::angular_velocity, 2.0 * kPi / 60.0},
    {"N", Dimension::force, 1.0, 0, true},
    {"J/m2", Dimension::surface_energy, 1.0, 0, true},
    {"mJ/m2", Dimension::surface_energy, 1e-3, -3, true},
    {"N/m", Dimension::surface_energy, 1.0, 0, true},     // surface tension (same dimension)
    {"mN/m", Dimension::surface_energy, 1e-3, -3, true},  // water: 72 mN/m
    {"J/m3", Dimension::energy_density, 1.0, 0, true},
    {"m/s2", Dimension::acceleration, 1.0, 0, true},
    {"J", Dimension::energy, 1.0, 0, true},
    {"eV", Dimension::energy, 1.602176634e-19},  // exact since the 2019 SI redefinition
    {"kg m2", Dimension::inertia, 1.0, 0, true},
    {"kg*m2", Dimension::inertia, 1.0, 0, true},
    {"Pa s", Dimension::viscosity, 1.0, 0, true},
    {"mPa s", Dimension::viscosity, 1e-3, -3, true},  // = cP; water at 20 C is about 1 mPa s
    {"Pa.s", Dimension::viscosity, 1.0, 0, true},
};

const UnitRow* find_unit(std::string_view name) {
  for (const auto& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

/// "a length (m, cm, mm, um)": what a value of dimension d should look like.
std::string expectation(Dimension d) {
  if (d == Dimension::dimensionless) return "a number without unit";
  const std::string name(dimension_name(d));
  const bool vowel = !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return std::string(vowel ? "an " : "a ") + name + " (" + accepted_units(d) + ")";
}

/// Quote a value for a message, cut to a readable length (fuzzed input can be megabytes).
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  out += s.size() > kMax ? std::string(s.substr(0, kMax)) + "..." : std::string(s);
  return out + "'";
}

/// One number at the front of `s`: its text span and value. Accepts a leading '+'.
struct NumberToken {
  std::string_view text;
  double value = 0.0;
  bool ok = false;
  bool out_of_range = false;
};

NumberToken take_number(std::string_view s) {
  NumberToken t;
  std::size_t start = (!s.empty() && s.front() == '+') ? 1 : 0;
  if (start == 1 && s.size() > 1 && s[1] == '-') return t;
  const char* first = s.data() + start;
  const auto r = std::from_chars(first, s.data() + s.size(), t.value);
  if (r.ec == std::errc::invalid_argument) return t;
  t.text = std::string_view(first, static_cast<std::size_t>(r.ptr - first));
  t.ok = r.ec == std::errc();
  t.out_of_range = r.ec == std::errc::result_out_of_range;
  return t;
}

/// The number `text` (a valid decimal literal) times 10^shift, with the shift done on the text so
/// the result is the correctly rounded double of the shifted decimal.
std::optional<double> shifted(std::string_view text, int shift) {
  std::string s(text);
  const auto e = s.find_first_of("eE");
  long long exponent = 0;
  if (e != std::string::npos) {
    const std::string_view tail = std::string_view(s).substr(e + 1);
    const char* b = tail.data() + ((!tail.empty() && tail.front() == '+') ? 1 : 0);
    const auto r = std::from_chars(b, tail.data() + tail.size(), exponent);
    if (r.ec != std::errc()) return std::nullopt;
    s.resize(e);
  }
  s += 'e';
  s += std::to_string(exponent + shift);
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Error text for a unit `u` that is not accepted for dimension d.
std::string unit_problem(std::string_view u, Dimension d) {
  const UnitRow* row = find_unit(u);
  if (row == nullptr) return "unknown unit " + quoted(u);
  if (d == Dimension::dimensionless) return "unit " + quoted(u) + " on a dimensionless number";
  const std::string name(dimension_name(row->dimension));
  const bool vowel = std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return "unit " + quoted(u) + " is " + (vowel ? "an " : "a ") + name;
}

template <class Result>
Result failure(std::string problem, Dimension d) {
  Result r;
  r.problem = std::move(problem);
  r.expected = expectation(d);
  r.error = r.problem + ", expected " + r.expected;
  return r;
}

/// Convert the number `t` with the (possibly empty) unit `u` to SI, or say why not.
std::optional<double> convert(const NumberToken& t, std::string_view u, Dimension d) {
  if (u.empty()) return t.value;
  if (u == "%" && d == Dimension::fraction) return shifted(t.text, -2);
  const UnitRow* row = find_unit(u);
  if (row == nullptr || row->dimension != d) return std::nullopt;
  const double v = row->decimal ? shifted(t.text, row->pow10).value_or(INFINITY) : t.value * row->factor;
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "dimensionless number";
    case Dimension::fraction: return "fraction";
    case Dimension::length: return "length";
    case Dimension::time: return "time";
    case Dimension::mass: return "mass";
    case Dimension::pressure: return "pressure";
    case Dimension::density: return "density";
    case Dimension::angle: return "angle";
    case Dimension::velocity: return "velocity";
    case Dimension::angular_velocity: return "angular velocity";
    case Dimension::force: return "force";
    case Dimension::surface_energy: return "surface energy";
    case Dimension::energy_density: return "energy density";
    case Dimension::acceleration: return "acceleration";
    case Dimension::energy: return "energy";
    case Dimension::inertia: return "moment of inertia";
    case Dimension::viscosity: return "viscosity";
  }
  return "value";
}

std::string accepted_units(Dimension d) {
  std::string s;
  for (const auto& u : kUnits) {
    if (u.dimension != d) continue;
    if (!s.empty()) s += ", ";
    s += u.name;
  }
  if (d == Dimension::fraction) return "a bare number or %";
  if (s.empty()) return "no unit";
  return s + "; a bare number is " + std::string(si_unit(d));
}

std::string_view si_unit(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "";
    case Dimension::fraction: return "";
    case Dimension::length: return "m";
    case Dimension::time: return "s";
    case Dimension::mass: return "kg";
    case Dimension::pressure: return "Pa";
    case Dimension::density: return "kg/m3";
    case Dimension::angle: return "rad";
    case Dimension::velocity: return "m/s";
    case Dimension::angular_velocity: return "rad/s";
    case Dimension::force: return "N";
    case Dimension::surface_energy: return "J/m2";
    case Dimension::energy_density: return "J/m3";
    case Dimension::acceleration: return "m/s2";
    case Dimension::energy: return "J";
    case Dimension::inertia: return "kg m2";
    case Dimension::viscosity: return "Pa s";
  }
  return "";
}

std::optional<double> unit_factor(std::string_view unit, Dimension d) {
  const UnitRow* row = find_unit(unit);
  if (row == nullptr || row->dimension != d) return std::nullopt;
  return row->factor;
}

ParsedValue parse_scalar(std::string_view text, Dimension d) {
  const std::string_view s = trim(text);
  if (s.empty()) return failure<ParsedValue>("an empty value", d);
  const NumberToken t = take_number(s);
  if (t.out_of_range) return failure<ParsedValue>(quoted(s) + " is out of the range of a double", d);
  if (!t.ok) return failure<ParsedValue>(quoted(s) + " is not a number", d);
  if (!std::isfinite(t.value)) return failure<ParsedValue>(quoted(s) + " is not finite", d);
  const std::string_view unit = trim(s.substr(static_cast<std::size_t>(t.text.data() + t.text.size() - s.data())));
  const bool known = unit.empty() || (unit == "%" && d == Dimension::fraction) || unit_factor(unit, d);
  // "0,24": a spreadsheet's decimal comma, not a unit ",24".
  if (!known && unit.size() > 1 && unit[0] == ',' && std::isdigit(static_cast<unsigned char>(unit[1])))
    return failure<ParsedValue>("a decimal comma: write " + std::string(t.text) + "." + std::string(unit.substr(1)), d);
  if (!known) return failure<ParsedValue>(unit_problem(unit, d), d);
  const auto v = convert(t, unit, d);
  if (!v) return failure<ParsedValue>(quoted(s) + " is out of the range of a double in SI", d);
  ParsedValue r;
  r.value = *v;
  return r;
}

ParsedVector parse_vector(std::string_view text, Dimension d) {
  const std::string_view s = trim(text);
  if (s.empty()) return failure<ParsedVector>("an empty value", d);
  NumberToken t[3];
  std::string_view rest = s;
  for (int i = 0; i < 3; ++i) {
    rest = trim(rest);
    t[i] = take_number(rest);
    if (t[i].out_of_range)
      return failure<ParsedVector>(quoted(s) + " has a number out of the range of a double", d);
    if (!t[i].ok) {
      return failure<ParsedVector>(quoted(s) + " is not three numbers", d);
    }
    if (!std::isfinite(t[i].value)) return failure<ParsedVector>(quoted(s) + " is not finite", d);
    rest = rest.substr(static_cast<std::size_t>(t[i].text.data() + t[i].text.size() - rest.data()));
    // Numbers must be separated: "1 2-3" is not three numbers.
    if (i < 2 && (rest.empty() || !is_space(rest.front())))
      return failure<ParsedVector>(quoted(s) + " is not three numbers", d);
  }
  const std::string_view unit = trim(rest);
  if (!unit.empty() && take_number(unit).ok)
    return failure<ParsedVector>(quoted(s) + " has more than three numbers", d);
  const bool known = unit.empty() || (unit == "%" && d == Dimension::fraction) || unit_factor(unit, d);
  if (!known) return failure<ParsedVector>(unit_problem(unit, d), d);
  Vec3 v{};
  for (int i = 0; i < 3; ++i) {
    const auto c = convert(t[i], unit, d);
    if (!c) return failure<ParsedVector>(quoted(s) + " is out of the range of a double in SI", d);
    v[static_cast<std::size_t>(i)] = *c;
  }
  ParsedVector r;
  r.value = v;
  return r;
}

std::string format_number(double v) {
  // Without a format argument to_chars gives the shortest round-trip text, but integers come out
  // with every digit of their exact value (2029684025427122192384, 95326756334118832): when the
  // scientific form needs fewer significant digits, take it (2.0296840254271222e+21).
  char plain[400], sci[64];
  const auto p = std::to_chars(plain, plain + sizeof plain, v);
  const std::string_view text(plain, static_cast<std::size_t>(p.ptr - plain));
  if (text.find_first_of(".e") == std::string_view::npos && text.size() > 15) {
    const auto e = std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific);
    const std::string_view s(sci, static_cast<std::size_t>(e.ptr - sci));
    const std::string_view mantissa = s.substr(0, s.find('e'));
    const std::size_t sci_digits = mantissa.size() - (v < 0) - (mantissa.find('.') != std::string_view::npos);
    const std::size_t plain_digits = text.find_last_not_of('0') + 1 - (v < 0);
    if (sci_digits < plain_digits) return std::string(s);
  }
  return std::string(text);
}

std::string format_scalar(double si_value, Dimension d) {
  if (d == Dimension::fraction) return format_percent(si_value) + " %";
  const std::string_view u = si_unit(d);
  return u.empty() ? format_number(si_value) : format_number(si_value) + " " + std::string(u);
}

std::string format_vector(const Vec3& si_value, Dimension d) {
  std::string s = format_number(si_value[0]) + " " + format_number(si_value[1]) + " " +
                  format_number(si_value[2]);
  const std::string_view u = si_unit(d);
  return u.empty() ? s : s + " " + std::string(u);
}

ParsedValue parse_percent(std::string_view text) {
  std::string_view s = trim(text);
  if (!s.empty() && s.back() == '%') s = trim(s.substr(0, s.size() - 1));
  const NumberToken t = take_number(s);
  const std::string expected = "a percentage (a number, optionally followed by %)";
  auto fail = [&](std::string problem) {
    ParsedValue r;
    r.problem = std::move(problem);
    r.expected = expected;
    r.error = r.problem + ", expected " + expected;
    return r;
  };
  if (s.empty()) return fail("an empty value");
  if (!t.ok || t.text.size() + static_cast<std::size_t>(t.text.data() - s.data()) != s.size())
    return fail(quoted(text) + " is not a number");
  if (!std::isfinite(t.value)) return fail(quoted(text) + " is not finite");
  const auto v = shifted(t.text, -2);
  if (!v) return fail(quoted(text) + " is out of the range of a double");
  ParsedValue r;
  r.value = *v;
  return r;
}

std::string format_percent(double fraction) {
  // Split the shortest text of `fraction` into digits D and exponent E (value = D * 10^E), then
  // write D * 10^(E + 2) as plain decimal text.
  const std::string s = format_number(fraction);
  if (!std::isfinite(fraction)) return s;
  std::size_t i = 0;
  std::string sign;
  if (s[0] == '-') {
    sign = "-";
    i = 1;
  }
  std::string digits;
  long exponent = 0;
  bool after_point = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '.') {
      after_point = true;
    } else if (c == 'e' || c == 'E') {
      exponent += std::stol(s.substr(i + 1));
      break;
    } else {
      digits += c;
      if (after_point) --exponent;
    }
  }
  const auto nz = digits.find_first_not_of('0');
  if (nz == std::string::npos) return sign + "0";
  digits.erase(0, nz);
  while (digits.size() > 1 && digits.back() == '0') {
    digits.pop_back();
    ++exponent;
  }
  exponent += 2;
  const long n = static_cast<long>(digits.size());
  std::string out;
  if (exponent >= 0 && exponent <= 21) {
    out = digits + std::string(static_cast<std::size_t>(exponent), '0');
  } else if (exponent < 0 && -exponent < n) {
    out = digits.substr(0, static_cast<std::size_t>(n + exponent)) + "." +
          digits.substr(static_cast<std::size_t>(n + exponent));
  } else if (exponent < 0 && -exponent - n <= 6) {
    out = "0." + std::string(static_cast<std::size_t>(-exponent - n), '0') + digits;
  } else {
    out = digits + "e" + std::to_string(exponent);
  }
  return sign + out;
}

double display_factor(std::string_view unit, Dimension d) {
  if (unit.empty()) return 1.0;
  const auto f = unit_factor(unit, d);
  return f ? *f : 1.0;
}

}  // namespace demcal::io
