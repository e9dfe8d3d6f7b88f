// The deck reader's typed attribute helpers: each reads one attribute, reports what is wrong
// with it and then returns nothing, so that reading goes on.
#include <charconv>
#include <cmath>

#include "deck_xml_reader.hpp"

namespace demcal::io::detail {

void DeckReader::check_attributes(const XMLElement* e, std::initializer_list<std::string_view> known,
                                  const std::vector<std::string_view>& more) {
  for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string_view n = a->Name();
    bool ok = false;
    for (auto k : known) ok = ok || k == n;
    for (auto k : more) ok = ok || k == n;
    if (ok) continue;
    std::string list;
    for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    for (auto k : more) list += (list.empty() ? "" : ", ") + std::string(k);
    warning(a->GetLineNum(), e->Name(), n, "an unknown attribute (ignored)",
            "one of: " + (list.empty() ? std::string("no attributes") : list));
  }
}

std::optional<std::string> DeckReader::text(const XMLElement* e, const char* name, bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required) missing(e, name, "a required attribute");
    return std::nullopt;
  }
  std::string v = a->Value();
  if (required && v.empty()) {
    attr_error(e, a, "an empty value", "a non-empty " + std::string(name));
    return std::nullopt;
  }
  return v;
}

std::optional<double> DeckReader::scalar(const XMLElement* e, const char* name, Dimension d,
                                         Range r, bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required) {
      const std::string dim(dimension_name(d));
      missing(e, name, "a required attribute (" + dim + ")");
    }
    return std::nullopt;
  }
  const ParsedValue p = parse_scalar(a->Value(), d);
  if (!p.value) {
    attr_error(e, a, quote(a->Value()) + " (" + p.problem + ")", p.expected);
    return std::nullopt;
  }
  if (!r.contains(*p.value)) {
    attr_error(e, a, quote(a->Value()), r.text ? r.text : "a finite value");
    return std::nullopt;
  }
  return p.value;
}

void DeckReader::warn_implausible_bare(const XMLElement* e, const char* name, Dimension d, double value, double low,
                                       double high, std::string_view usual_unit) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr || (value >= low && value <= high)) return;
  if (!parse_scalar(a->Value(), Dimension::dimensionless).value) return;  // it has a unit: as written
  std::string number = a->Value();
  number.erase(0, number.find_first_not_of(" \t\r\n"));
  number.erase(number.find_last_not_of(" \t\r\n") + 1);
  warning(a->GetLineNum(), e->Name(), name,
          quote(a->Value()) + " (a number without a unit is SI: " + number + " " + std::string(si_unit(d)) + ")",
          "a " + std::string(dimension_name(d)) + " with its unit, e.g. '" + number + " " + std::string(usual_unit) +
              "' (check the value)");
}

std::optional<Vec3> DeckReader::vector(const XMLElement* e, const char* name, Dimension d,
                                       bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required)
      missing(e, name, "a required attribute (three numbers, " + std::string(dimension_name(d)) + ")");
    return std::nullopt;
  }
  const ParsedVector p = parse_vector(a->Value(), d);
  if (!p.value) {
    attr_error(e, a, quote(a->Value()) + " (" + p.problem + ")", "three numbers, " + p.expected);
    return std::nullopt;
  }
  return p.value;
}

namespace {

/// Normalise v unless it already has unit length to within rounding, so that a written unit vector
/// reads back bit-identical (dividing by a norm of 1 +- 1 ulp would move it).
template <std::size_t N>
std::array<double, N> normalised(std::array<double, N> v) {
  double n2 = 0;
  for (double x : v) n2 += x * x;
  const double n = std::sqrt(n2);
  if (std::abs(n - 1.0) <= 1e-14) return v;
  for (double& x : v) x /= n;
  return v;
}

}  // namespace

std::optional<Vec3> DeckReader::direction(const XMLElement* e, const char* name, bool required) {
  const auto v = vector(e, name, Dimension::dimensionless, required);
  if (!v) return std::nullopt;
  const double n2 = (*v)[0] * (*v)[0] + (*v)[1] * (*v)[1] + (*v)[2] * (*v)[2];
  // n2 may overflow to inf for huge components; such a direction is still a direction.
  if (!(n2 > 0) || !std::isfinite(std::sqrt(n2))) {
    attr_error(e, e->FindAttribute(name), quote(e->Attribute(name)),
               n2 > 0 ? "a direction of moderate magnitude" : "a non-zero direction");
    return std::nullopt;
  }
  return normalised(*v);
}

std::optional<Quat> DeckReader::quaternion(const XMLElement* e, const char* name) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) return std::nullopt;
  const std::string_view s = a->Value();
  Quat q{};
  std::size_t pos = 0;
  int count = 0;
  bool bad = false;
  while (pos < s.size()) {
    while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\t' || s[pos] == '\n' || s[pos] == '\r')) ++pos;
    if (pos >= s.size()) break;
    std::size_t end = pos;
    while (end < s.size() && s[end] != ' ' && s[end] != '\t' && s[end] != '\n' && s[end] != '\r') ++end;
    const ParsedValue p = parse_scalar(s.substr(pos, end - pos), Dimension::dimensionless);
    if (!p.value || count >= 4) {
      bad = true;
      break;
    }
    q[static_cast<std::size_t>(count++)] = *p.value;
    pos = end;
  }
  if (bad || count != 4) {
    attr_error(e, a, quote(s), "four finite numbers w x y z (a unit quaternion)");
    return std::nullopt;
  }
  double n2 = 0;
  for (double x : q) n2 += x * x;
  if (!(n2 > 0) || !std::isfinite(n2)) {
    attr_error(e, a, quote(s), "a non-zero quaternion w x y z");
    return std::nullopt;
  }
  return normalised(q);
}

template <class T>
std::optional<T> DeckReader::integer(const XMLElement* e, const char* name, T min_value, bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required) missing(e, name, "a required attribute (an integer)");
    return std::nullopt;
  }
  std::string_view s = a->Value();
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || v < min_value) {
    attr_error(e, a, quote(a->Value()),
               "a whole number >= " + std::to_string(min_value) + " (no unit)");
    return std::nullopt;
  }
  return v;
}

// The integers the section readers read: a factory's count and its seed.
template std::optional<long> DeckReader::integer<long>(const XMLElement*, const char*, long, bool);
template std::optional<unsigned long> DeckReader::integer<unsigned long>(const XMLElement*, const char*,
                                                                         unsigned long, bool);

std::optional<std::string> DeckReader::choice(const XMLElement* e, const char* name,
                                              std::initializer_list<std::string_view> allowed,
                                              bool required) {
  const auto v = text(e, name, required);
  if (!v) return std::nullopt;
  std::string list;
  for (auto k : allowed) {
    if (k == *v) return v;
    list += (list.empty() ? "" : " | ") + std::string(k);
  }
  attr_error(e, e->FindAttribute(name), quote(*v), "one of " + list);
  return std::nullopt;
}

}  // namespace demcal::io::detail
