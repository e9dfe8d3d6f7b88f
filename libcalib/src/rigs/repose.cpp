// The repose rig: the seed paper's funnel angle of repose (4.1). A funnel standing on a plate is
// filled with `mass` of one particle type or of a blend, the grains settle, the funnel is lifted at
// lift_speed, the pile settles, and its side silhouette is measured (pile_profile.hpp).
//
// Scene (world frame, z up, the funnel axis is the z axis):
//  - plate: the plane z = 0 of the surface material (the paper's PMMA). An infinite plane is the
//    cheapest wall; the pile never reaches an edge of a real plate.
//  - funnel: refsolver::make_funnel_mesh of the funnel material, outlet down, standing with its
//    outlet outlet_gap above the plate (default 0: on the plate, so the plate closes the outlet
//    while the grains settle; a gap smaller than the grains also holds them). The paper's funnel is
//    304 stainless steel, but set-up values are numbers, so the material is chosen by name: the
//    first equipment material whose name contains "steel" (any case), else the first equipment
//    material other than the surface, else the surface material itself. The paper gives no
//    dimensions; the defaults (150 mm top, 90 mm outlet, 50 mm cone, 10 mm spout) give an outlet of
//    five chicken dice, wide enough that the sticky dice do not arch over it (with a 50 mm outlet
//    69 of 74 Kung Pao chicken dice rose with the funnel).
//    Above the cone stands a hopper, a thin cylinder wall of the top diameter lifted with the
//    funnel, as tall as the loose fill needs, so any mass fits without a tall funnel to lift: the
//    lift only has to raise the outlet above the pile, not a long cone.
//  - fill: the grains are placed directly inside the funnel, not poured from above: a cubic lattice
//    (odd layers shifted by half a pitch) whose pitch is 1.01 x the largest piece's bounding
//    diameter (at the largest scale its distribution allows), sites whose bounding sphere lies
//    inside the spout, cone or hopper and above the plate, filled from the bottom up until `mass`
//    is reached. Each site gets a random orientation and a scale drawn from
//    its type; for a blend, each site takes the component furthest below its mass share so far, so
//    the fractions hold at every height and overall within one piece. The lattice is loose (a fifth
//    to a third of the volume is solid), so the fill shrinks to about half its height while settling.
//  - timeline: settle for settle_time (default 0.5 s: the loose fill shrinks by about half its
//    height, a fall of ~0.1 m taking 0.15 s; the rest lets the packing come to rest); then a
//    translation kinematic lifts funnel and hopper at lift_speed. A stop observer ends the run
//    once the outlet is above every grain (all have left the funnel) and every grain has then been
//    at rest (|v| < 5 mm/s) for 0.1 s, or at the duration cap (grains arched in the funnel rise
//    with it; the measurement ignores them: they are not on the plate).
//  - a plug: when more than plug_fraction (default half) of the fill rides up in the funnel, the
//    repeat fails with that reason rather than measuring the heap of the pieces that fell first (a
//    lab would not photograph it either); a few pieces clinging to the funnel are left out and the
//    pile measured.
//
// Measurement: the last frame's spheres (physical radii), the profile seen along view_count
// directions (default 16, spread over 180 degrees; the lab photographs one, set 1 for that), the
// band 20 % .. 80 % of the pile's height (pile_profile.hpp gives the reasons). value = mean angle;
// extras left_angle, right_angle, height, foot radius; series profile_r, profile_h (first view),
// profile_r_K, profile_h_K (view K = 2 .. view_count).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/calib/pile_profile.hpp"
#include "demcal/io/mass_properties.hpp"
#include "demcal/io/size_sampling.hpp"
#include "demcal/refsolver/geometry/funnel.hpp"
#include "demcal/refsolver/solver.hpp"
#include "rig_list.hpp"
#include "scene_util.hpp"

namespace demcal::calib {
namespace {

/// Speed below which a grain counts as settled, m/s: a pile creeping at 5 mm/s changes its angle
/// by far less than the measurement's spread before it stops.
constexpr double kRestSpeed = 5e-3;
/// Time every grain must stay below kRestSpeed, s.
constexpr double kRestTime = 0.1;
/// How long a plug (more than half the fill riding in the funnel, clear of the pile at rest below
/// it) may drip before the run ends, s.
constexpr double kPlugWait = 1.0;
/// Saved frames: the measurement needs the last one only; a few more show the run in ParaView.
constexpr double kSaveInterval = 0.5;

struct Component {
  const io::ParticleType* type = nullptr;
  double fraction = 1.0;
  double mass = 0.0;       ///< kg at scale 1
  double bounding = 0.0;   ///< m, bounding radius about the centre of mass at scale 1
  double largest = 1.0;    ///< largest scale of its distribution
  double placed = 0.0;     ///< kg placed so far
};

bool contains_steel(const std::string& name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("steel") != std::string::npos;
}

/// The funnel's material (see the notes at the top).
std::string funnel_material(const io::Deck& deck, const std::string& surface, const std::string& asked) {
  if (!asked.empty()) {
    for (const auto& m : deck.materials)
      if (m.name == asked) return asked;
    throw std::invalid_argument("repose: the deck has no material '" + asked + "' for the funnel");
  }
  for (const auto& m : deck.materials)
    if (m.type == io::MaterialType::equipment && contains_steel(m.name)) return m.name;
  for (const auto& m : deck.materials)
    if (m.type == io::MaterialType::equipment && m.name != surface) return m.name;
  return surface;
}

std::vector<Component> components(const io::Deck& deck, const TestSpec& spec) {
  std::vector<BlendComponent> blend = spec.blend;
  if (blend.empty()) {
    if (spec.particle.empty())
      throw std::invalid_argument("the repose test needs a particle type (--particle) or a blend (--blend)");
    blend.push_back({spec.particle, 1.0});
  } else if (!spec.particle.empty()) {
    throw std::invalid_argument("the repose test takes a particle type or a blend, not both");
  }
  std::vector<Component> out;
  for (const auto& b : blend) {
    Component c;
    c.type = &rig_util::require_particle_type(deck, b.type);
    c.fraction = b.mass_fraction;
    const io::Material& mat = rig_util::require_material(deck, c.type->material);
    c.mass = io::effective_mass_properties(*c.type, mat.density).mass;
    for (const auto& s : rig_util::template_shape(deck, *c.type, 1.0))
      c.bounding = std::max(c.bounding, rig_util::norm(s.offset) + std::max(s.radius, s.contact_radius));
    const double big = c.type->size.largest_scale();
    c.largest = std::isfinite(big) && big > 0 ? big : 1.0;
    out.push_back(c);
  }
  return out;
}

/// Lattice sites (centres) inside the funnel and its hopper whose bounding sphere of radius b fits:
/// above the plate, inside the spout, cone or hopper over the sphere's whole height, below the
/// hopper's top (hopper: a cylinder of the top diameter, `hopper` high, on the cone's top).
std::vector<io::Vec3> fill_sites(const refsolver::FunnelShape& f, double gap, double hopper,
                                 double pitch, double b) {
  const double r_out = 0.5 * f.outlet_diameter, r_top = 0.5 * f.top_diameter;
  const double z_cone = gap + f.spout_length, z_top = z_cone + f.cone_height + hopper;
  // Funnel radius at height z; at the sphere's lowest height it is the narrowest over the sphere.
  auto radius_at = [&](double z) {
    if (z <= z_cone) return r_out;
    return r_out + (r_top - r_out) * std::min(1.0, (z - z_cone) / f.cone_height);
  };
  // The cone wall leans outwards: a sphere clear of it in the horizontal by b * sqrt(1 + lean^2)
  // is clear of the slanted wall by b.
  const double lean = std::hypot(1.0, (r_top - r_out) / f.cone_height);
  std::vector<io::Vec3> sites;
  const int n_xy = static_cast<int>(std::floor(r_top / pitch)) + 1;
  int layer = 0;
  for (double z = gap + b * 1.001; z + b <= z_top; z += pitch, ++layer) {
    const double room = radius_at(z - b) - b * lean;
    // Odd layers are shifted by half a pitch: the pieces settle into the gaps of the layer below
    // instead of stacking in columns.
    const double shift = (layer % 2) * 0.5 * pitch;
    for (int i = -n_xy; i <= n_xy; ++i)
      for (int j = -n_xy; j <= n_xy; ++j) {
        const double x = i * pitch + shift, y = j * pitch + shift;
        if (std::hypot(x, y) <= room) sites.push_back({x, y, z});
      }
  }
  return sites;
}

/// The funnel's outlet height and whether a body rides with the funnel: it reaches above the
/// outlet (it is in the funnel or hangs from its rim) and moves with it (speed relative to the
/// funnel below kRestSpeed). Sticky pieces that arch or cling to the wall rise with the funnel and
/// never reach the plate; the stop and the measurement leave them out.
struct FunnelLift {
  double lift_start = 0.0, lift_speed = 0.0, gap = 0.0, bounding = 0.0;

  double outlet(double t) const { return gap + lift_speed * std::max(0.0, t - lift_start); }
  bool carried(double t, const std::array<double, 3>& position, const std::array<double, 3>& velocity) const {
    if (t <= lift_start || position[2] + bounding <= outlet(t)) return false;
    return std::hypot(velocity[0], velocity[1], velocity[2] - lift_speed) < kRestSpeed;
  }
};

/// Ends the run once the funnel has cleared the pile and the pile is at rest. The pieces the
/// funnel carries (FunnelLift::carried) count neither as in the funnel nor as moving, so a sticky
/// fill whose last pieces cling to the funnel stops when its pile is at rest, not at the duration
/// cap (a pile of sticky lentils: 3.6 s simulated waiting for the cap, the pile at rest by 1.3 s).
/// While pieces are carried, the outlet must clear the pile by one piece (twice the bounding
/// radius), so a piece hanging from the rim is clear of the pile it is measured without.
class ReposeStop : public refsolver::Observer {
 public:
  explicit ReposeStop(const FunnelLift& lift) : lift_(lift) {}

  bool on_check(double t, const refsolver::System& system, const char** reason) override {
    if (t <= lift_.lift_start) return false;
    const double outlet = lift_.outlet(t);
    double top = -INFINITY, resting_top = -INFINITY, fastest = 0.0;
    std::size_t carried = 0;
    for (std::size_t b = 0; b < system.body_count(); ++b) {
      const auto x = system.position(b), v = system.velocity(b);
      if (lift_.carried(t, {x[0], x[1], x[2]}, {v[0], v[1], v[2]})) {
        ++carried;
        continue;
      }
      const double speed = v.norm();
      top = std::max(top, x[2] + lift_.bounding);
      fastest = std::max(fastest, speed);
      if (speed < kRestSpeed) resting_top = std::max(resting_top, x[2] + lift_.bounding);
    }
    const bool any_carried = carried > 0;
    // A plug that drips: the pieces it lets fall keep the pile from ever being at rest, and the
    // run would go on to the duration cap (a peanut fill at 1.5 J/m2, 756 of its 1100 pieces in the
    // funnel: 8.8 s, 23 minutes). Once more than half the fill has ridden in the funnel, clear of
    // the resting pile by a piece, for kPlugWait, the run ends (and the repeat fails: a plug).
    if (2 * carried > system.body_count() && outlet > resting_top + 2.0 * lift_.bounding) {
      if (plug_since_ < 0) plug_since_ = t;
      if (t - plug_since_ >= kPlugWait) {
        *reason = "repose: more than half the fill rides in the funnel, clear of the pile (a plug), for 1 s";
        return true;
      }
    } else {
      plug_since_ = -1.0;
    }
    if (!cleared_) {
      if (outlet <= top + (any_carried ? 2.0 * lift_.bounding : 0.0)) return false;
      cleared_ = true;
    }
    if (fastest >= kRestSpeed) {
      rest_since_ = -1.0;
      return false;
    }
    if (rest_since_ < 0) rest_since_ = t;
    if (t - rest_since_ >= kRestTime) {
      *reason = any_carried ? "repose: the funnel has cleared the pile, the pile is at rest, pieces cling to the funnel"
                            : "repose: the funnel has cleared the pile and the pile is at rest";
      return true;
    }
    return false;
  }

 private:
  FunnelLift lift_;
  bool cleared_ = false;
  double rest_since_ = -1.0;
  double plug_since_ = -1.0;
};

double positive_setup(const Rig& rig, const TestSpec& spec, std::string_view name, bool allow_zero) {
  const double v = setup_value(rig, spec, name);
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0)) {
    io::Dimension d = io::Dimension::dimensionless;
    for (const auto& p : rig.setup)
      if (p.name == name) d = p.dimension;
    throw std::invalid_argument(fmt::format("{} must be {} 0, got {}", name, allow_zero ? ">=" : ">", io::format_scalar(v, d)));
  }
  return v;
}

RigScene build(const io::Deck& deck, const TestSpec& spec, unsigned long seed) {
  const Rig& rig = repose_rig();
  const double mass = positive_setup(rig, spec, "mass", false);
  const double lift_speed = positive_setup(rig, spec, "lift_speed", false);
  const double gap = positive_setup(rig, spec, "outlet_gap", true);
  const double settle = positive_setup(rig, spec, "settle_time", true);
  const double views = positive_setup(rig, spec, "view_count", false);
  const double plug_fraction = positive_setup(rig, spec, "plug_fraction", true);
  if (plug_fraction > 1.0)
    throw std::invalid_argument(fmt::format("plug_fraction must be <= 100 %, got {:.4g} %", 100 * plug_fraction));
  refsolver::FunnelShape funnel;
  funnel.top_diameter = positive_setup(rig, spec, "funnel_top_diameter", false);
  funnel.outlet_diameter = positive_setup(rig, spec, "funnel_outlet_diameter", false);
  funnel.spout_length = positive_setup(rig, spec, "funnel_spout_length", true);
  if (funnel.outlet_diameter >= funnel.top_diameter)
    throw std::invalid_argument("funnel_outlet_diameter must be smaller than funnel_top_diameter");

  std::vector<Component> comps = components(deck, spec);
  const std::string funnel_mat = funnel_material(deck, spec.surface, spec.funnel);
  rig_util::require_material(deck, spec.surface);
  for (const auto& c : comps) {
    rig_util::require_interaction(deck, c.type->material, spec.surface);
    rig_util::require_interaction(deck, c.type->material, funnel_mat);
    for (const auto& d : comps) rig_util::require_interaction(deck, c.type->material, d.type->material);
  }
  double b_max = 0.0, pieces = 0.0;  // pieces of scale 1 in `mass`
  for (const auto& c : comps) {
    b_max = std::max(b_max, c.bounding * c.largest);
    pieces += c.fraction * mass / c.mass;
  }
  const double pitch = 2.02 * b_max;  // 1 % clearance: no two pieces touch at t = 0
  const double g = rig_util::gravity_magnitude(deck, "repose");
  if (funnel.outlet_diameter < 2.0 * b_max * 1.05)
    throw std::invalid_argument(fmt::format(
        "funnel_outlet_diameter {:.4g} mm is narrower than the largest piece ({:.4g} mm)",
        funnel.outlet_diameter * 1e3, 2e3 * b_max));

  // Sites needed: the pieces of scale 1 in the mass plus a margin for the size draws (30 % covers
  // a scale 10 % below 1 on average). The hopper grows by half a pitch until the lattice holds them.
  const std::size_t needed = static_cast<std::size_t>(std::ceil(1.3 * pieces)) + 4;
  funnel.cone_height = positive_setup(rig, spec, "funnel_cone_height", false);
  double hopper = 0.0;
  std::vector<io::Vec3> sites = fill_sites(funnel, gap, hopper, pitch, b_max);
  while (sites.size() < needed && hopper < 5.0) {
    hopper += 0.5 * pitch;
    sites = fill_sites(funnel, gap, hopper, pitch, b_max);
  }
  // Bottom-up, then by angle and radius, so the fill order is the same on every platform.
  std::sort(sites.begin(), sites.end(), [](const io::Vec3& a, const io::Vec3& b) {
    if (a[2] != b[2]) return a[2] < b[2];
    const double ra = std::hypot(a[0], a[1]), rb = std::hypot(b[0], b[1]);
    if (ra != rb) return ra < rb;
    return std::atan2(a[1], a[0]) < std::atan2(b[1], b[0]);
  });

  RigScene scene;
  std::string what = spec.particle;
  for (const auto& b : spec.blend) what += (what.empty() ? "" : "+") + b.type;
  scene.deck = rig_util::scene_deck(deck, fmt::format("repose test: {} on {}", what, spec.surface));
  scene.deck.simulation.gravity = {0, 0, -g};
  scene.deck.geometries.push_back(rig_util::make_plane_plate("plate", spec.surface, {0, 0, 0}, {0, 0, 1}));
  io::Geometry fg;
  fg.name = "funnel";
  fg.material = funnel_mat;
  fg.kind = io::Geometry::Kind::mesh;
  fg.mesh = refsolver::make_funnel_mesh(funnel);
  for (auto& v : fg.mesh.vertices) v[2] += gap;
  io::Kinematic lift;
  lift.kind = io::Kinematic::Kind::translation;
  lift.velocity = {0, 0, lift_speed};
  lift.start = settle;
  fg.kinematics.push_back(lift);
  if (hopper > 0) {
    // The hopper: a thin cylindrical wall on the cone's top, lifted with the funnel.
    io::Geometry h;
    h.name = "hopper";
    h.material = funnel_mat;
    h.kind = io::Geometry::Kind::cylinder;
    h.base = {0, 0, gap + funnel.spout_length + funnel.cone_height};
    h.axis = {0, 0, 1};
    h.radius = 0.5 * funnel.top_diameter;
    h.height = hopper;
    h.kinematics = fg.kinematics;
    scene.deck.geometries.push_back(h);
  }
  scene.deck.geometries.push_back(fg);

  std::mt19937_64 rng(seed);
  // A fill of single spheres of one fixed size draws nothing from the seed (an orientation does
  // not change a sphere), and every seed would make the same pile. Such a fill is stirred instead:
  // each piece starts with a random velocity of up to 1 % of sqrt(g b) per axis (b its radius; a
  // few mm/s, against the ~1 m/s of the settling), and the piles of two seeds part within the
  // settling. Other fills are not stirred, so their piles do not change with this rule.
  const bool seedless = std::all_of(comps.begin(), comps.end(), [](const Component& c) {
    return c.type->spheres.size() == 1 && c.type->size.kind == io::SizeDistributionKind::fixed;
  });
  const double stir = 0.01 * std::sqrt(g * b_max);
  double placed = 0.0;
  std::size_t used = 0;
  for (; used < sites.size() && placed < mass; ++used) {
    // The component furthest below its share of what has been placed so far (ties: blend order).
    std::size_t k = 0;
    double worst = INFINITY;
    for (std::size_t i = 0; i < comps.size(); ++i) {
      const double share = comps[i].placed - comps[i].fraction * placed;
      if (share < worst - 1e-15) worst = share, k = i;
    }
    io::ExplicitParticle p;
    p.type = comps[k].type->name;
    p.orientation = rig_util::random_orientation(rng);
    p.scale = io::sample_scale(comps[k].type->size, rng);
    p.position = sites[used];
    if (seedless)
      for (int a = 0; a < 3; ++a) p.velocity[a] = stir * (2.0 * io::uniform01(rng) - 1.0);
    const double m = comps[k].mass * p.scale * p.scale * p.scale;
    comps[k].placed += m;
    placed += m;
    scene.deck.particles.push_back(p);
  }
  if (placed < mass)
    throw std::invalid_argument(fmt::format(
        "the funnel and its {:.0f} mm hopper hold {:.1f} g of the fill, not the {:.1f} g asked "
        "(the pieces drawn are much larger than their types' scale 1)", hopper * 1e3, placed * 1e3,
        mass * 1e3));

  // Duration cap: the outlet must rise above the fill's top (all grains then are out), then the
  // pile settles; 2 s covers a slow collapse.
  const double fill_top = sites[used - 1][2] + b_max;
  scene.options.duration = settle + (fill_top + pitch) / lift_speed + 2.0;
  scene.options.save_interval = kSaveInterval;
  scene.options.check_interval = 2e-3;
  scene.stop = std::make_shared<ReposeStop>(FunnelLift{settle, lift_speed, gap, b_max});
  scene.context["mass"] = placed;
  scene.context["pieces"] = static_cast<double>(used);
  scene.context["lift_start"] = settle;
  scene.context["lift_speed"] = lift_speed;
  scene.context["outlet_gap"] = gap;
  scene.context["bounding_radius"] = b_max;
  scene.context["funnel_cone_height"] = funnel.cone_height;
  scene.context["hopper_height"] = hopper;
  scene.context["pitch"] = pitch;
  scene.context["view_count"] = std::round(views);
  scene.context["plug_fraction"] = plug_fraction;
  for (const auto& c : comps) scene.context["mass:" + c.type->name] = c.placed;
  return scene;
}

RepeatValue measure(const RigScene& scene, const refsolver::Trajectory& trajectory) {
  if (trajectory.frames.empty()) throw std::runtime_error("repose: the run saved no frame");
  const refsolver::Frame& last = trajectory.frames.back();
  if (last.t <= scene.context.at("lift_start"))
    throw std::runtime_error(fmt::format("repose: the run ended at t = {} s, before the funnel was lifted", last.t));
  PileProfileOptions o;
  o.view_count = static_cast<int>(scene.context.at("view_count"));
  // The pieces the funnel carries are not on the plate (FunnelLift::carried).
  const FunnelLift lift{scene.context.at("lift_start"), scene.context.at("lift_speed"),
                        scene.context.at("outlet_gap"), scene.context.at("bounding_radius")};
  refsolver::Frame on_plate{last.t, {}};
  for (const auto& b : last.bodies)
    if (!lift.carried(last.t, b.position, b.velocity)) on_plate.bodies.push_back(b);
  // A plug: the funnel's constant lift is an inertial frame, so pieces at rest in it stay there.
  if (on_plate.bodies.empty())
    throw std::runtime_error(fmt::format(
        "repose: no pile: all {} pieces stick in the funnel and rise with it (at t = {:.3g} s)",
        last.bodies.size(), last.t));
  // More than plug_fraction (default half) of the fill still in the funnel: what lies on the plate
  // is a heap of the pieces that fell first, not the fill's pile, and a lab would not photograph
  // it. Measured, such heaps read low (Kung Pao chicken dice at 0.88 J/m2: 3 of 20 seeds kept
  // 38-55 of their 74-76 pieces in the funnel and read 6.7-28 deg, pulling the mean of the 20 from
  // 37.1 down to 34.6 deg).
  const std::size_t carried = last.bodies.size() - on_plate.bodies.size();
  if (static_cast<double>(carried) > scene.context.at("plug_fraction") * static_cast<double>(last.bodies.size()))
    throw std::runtime_error(fmt::format(
        "repose: a plug: {} of the {} pieces stay in the funnel and rise with it (at t = {:.3g} s); the {} on "
        "the plate are not the fill's pile",
        carried, last.bodies.size(), last.t, on_plate.bodies.size()));
  const PileProfile p = measure_pile_profile(frame_spheres(trajectory, on_plate), o);
  RepeatValue r;
  r.value = p.mean_angle;
  r.extras["left_angle"] = p.left_angle;
  r.extras["right_angle"] = p.right_angle;
  r.extras["height"] = p.height;
  double foot = 0.0;
  for (const auto& v : p.views) foot += 0.5 * (v.right.foot - v.left.foot) / p.views.size();
  r.extras["foot_radius"] = foot;
  r.extras["stray_spheres"] = p.spheres_dropped;
  r.extras["carried_pieces"] = static_cast<double>(carried);
  int steep = 0;
  for (const auto& v : p.views) steep += !v.left.fitted + !v.right.fitted;
  r.extras["steep_flanks"] = steep;  // flanks measured from the band's crossings, not fitted
  r.extras["settled_time"] = last.t;
  r.series["profile_r"] = p.r;
  r.series["profile_h"] = p.h;
  // The other views' profiles: other photographs of the same pile (a diagnosis averages them).
  for (std::size_t k = 1; k < p.views.size(); ++k) {
    r.series[fmt::format("profile_r_{}", k + 1)] = p.views[k].r;
    r.series[fmt::format("profile_h_{}", k + 1)] = p.views[k].h;
  }
  return r;
}

}  // namespace

const Rig& repose_rig() {
  static const Rig rig{
      "repose",
      "angle of repose",
      io::Dimension::angle,
      "deg",
      "Funnel test: a funnel (cone frustum with a spout, of the equipment material named like steel) "
      "standing on a plate of the surface material is filled with `mass` of one particle type or of "
      "a blend (placed directly in the funnel on a loose lattice), the grains settle for settle_time, "
      "the funnel is lifted at lift_speed until it clears the pile, and the pile settles (all grains "
      "below 5 mm/s for 0.1 s). Measured: the angle of a line fitted to each flank of the pile's side "
      "silhouette between 20 % and 80 % of its height, averaged over view_count directions; extras "
      "left_angle, right_angle, height, foot_radius; series profile_r, profile_h (first view) and "
      "profile_r_K, profile_h_K (view K).",
      {{"mass", io::Dimension::mass, 0.25, "mass of the fill (paper: 250 g)"},
       {"lift_speed", io::Dimension::velocity, 0.02, "speed the funnel is lifted at (paper: 20 mm/s)"},
       {"outlet_gap", io::Dimension::length, 0.0,
        "height of the funnel's outlet above the plate while filled (0: standing on the plate)"},
       {"settle_time", io::Dimension::time, 0.5, "time the fill settles in the funnel before the lift"},
       {"plug_fraction", io::Dimension::fraction, 0.5,
        "a repeat fails as a plug when more than this share of the fill's pieces rides up in the funnel "
        "(1: measure whatever reached the plate)"},
       {"view_count", io::Dimension::dimensionless, 16,
        "directions the silhouette is seen from, over 180 deg (the lab photographs 1; 16 halve the "
        "spread between piles that 1 leaves, see docs/virtual-tests.md)"},
       {"funnel_top_diameter", io::Dimension::length, 0.15, "funnel's top opening (paper: not given)"},
       {"funnel_outlet_diameter", io::Dimension::length, 0.09, "funnel's outlet (paper: not given)"},
       {"funnel_spout_length", io::Dimension::length, 0.01, "cylindrical spout below the cone"},
       {"funnel_cone_height", io::Dimension::length, 0.05, "height of the cone part"}},
      &build,
      &measure,
  };
  return rig;
}

}  // namespace demcal::calib
