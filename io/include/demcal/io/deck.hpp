// The deck: what an EDEM user defines in Creator, as plain value types.
//
// Everything here is SI (m, kg, s, Pa, J/m^2, rad). Units are converted once, by the reader
// (deck_xml.hpp); the solver and the calibration never see a unit string. These structs hold no
// behaviour beyond small look-ups, so a deck can be built in code, compared, copied and changed by
// parameter path (libcalib) without touching XML.
//
// The layout follows docs/deck-format.md (the contract, version 1) and EDEM's Creator tree:
// materials, interactions per unordered pair, physics chains, particle types (multi-sphere templates
// with size distributions), geometries with kinematics, explicit particles and factories, and the
// simulation settings.
#pragma once

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace demcal::io {

using Vec3 = std::array<double, 3>;
/// Unit quaternion, w x y z.
using Quat = std::array<double, 4>;

/// Where an element was read from (1-based line, 0 when built in code). Provenance, not content:
/// two SourceLines always compare equal, so a deck written and read back equals the original.
struct SourceLine {
  int line = 0;
  friend bool operator==(const SourceLine&, const SourceLine&) { return true; }
};

enum class MaterialType { bulk, equipment };

struct Material {
  std::string name;
  MaterialType type = MaterialType::bulk;
  double poisson = 0.25;        ///< Poisson's ratio, 0 <= nu < 0.5.
  double shear_modulus = 1e6;   ///< G in Pa (EDEM stores G; E = 2 (1 + nu) G).
  double density = 1000.0;      ///< Solids density in kg/m^3.
  double work_function = 0.0;   ///< J (EDEM's electrostatics; carried, unused by the contact laws).
  SourceLine source;

  double youngs_modulus() const { return 2.0 * (1.0 + poisson) * shear_modulus; }
  bool operator==(const Material&) const = default;
};

/// Contact coefficients of one unordered material pair (a material with itself too).
struct Interaction {
  std::string a, b;
  double restitution = 0.5;       ///< Coefficient of restitution, 0 < e <= 1.
  double static_friction = 0.5;   ///< Coefficient of static friction, >= 0.
  double rolling_friction = 0.0;  ///< Coefficient of rolling friction, >= 0 (dimensionless).
  SourceLine source;

  bool same_pair(const std::string& x, const std::string& y) const {
    return (a == x && b == y) || (a == y && b == x);
  }
  bool operator==(const Interaction&) const = default;
};

/// Per-pair row of a physics model (EDEM stores these as name1, name2, value rows).
struct ModelPair {
  std::string a, b;
  std::map<std::string, double> values;  ///< Parameter name -> SI value (e.g. surface_energy J/m^2).
  SourceLine source;

  bool same_pair(const std::string& x, const std::string& y) const {
    return (a == x && b == y) || (a == y && b == x);
  }
  bool operator==(const ModelPair&) const = default;
};

/// One model of a physics chain, by the name the deck uses ("hertz-mindlin", "jkr",
/// "rolling-friction", and later the diagnosis' laws). Which names, types and parameters exist is
/// the model catalogue's business (model_catalog.hpp), so a new law needs no change here.
struct Model {
  std::string name;                      ///< e.g. "rolling-friction"
  std::string type;                      ///< variant, e.g. "standard" | "rvd" | "type-c"; may be empty
  std::map<std::string, double> params;  ///< Model-wide parameters, SI (e.g. damping for type-c).
  std::vector<ModelPair> pairs;          ///< Per material pair rows (e.g. JKR surface energy).
  SourceLine source;

  const ModelPair* pair(const std::string& x, const std::string& y) const {
    for (const auto& p : pairs)
      if (p.same_pair(x, y)) return &p;
    return nullptr;
  }
  bool operator==(const Model&) const = default;
};

/// An ordered list of models: EDEM's base model first, then cohesion, rolling, extra forces.
struct PhysicsChain {
  std::vector<Model> models;

  const Model* find(const std::string& name) const {
    for (const auto& m : models)
      if (m.name == name) return &m;
    return nullptr;
  }
  Model* find(const std::string& name) {
    for (auto& m : models)
      if (m.name == name) return &m;
    return nullptr;
  }
  bool operator==(const PhysicsChain&) const = default;
};

struct Physics {
  PhysicsChain particle_particle;
  PhysicsChain particle_geometry;
  /// Forces on whole bodies besides gravity (<physics><body-forces>), e.g. "air-drag": model-wide
  /// parameters only, no pair rows. Empty = none (the deck's behaviour before the chain existed).
  PhysicsChain body_forces;
  bool operator==(const Physics&) const = default;
};

/// One sphere of a multi-sphere template, in the body frame of the template as written.
struct Sphere {
  Vec3 position{0, 0, 0};   ///< m
  double radius = 0.0;      ///< Physical radius, m (mass properties use it).
  double contact_radius = 0.0;  ///< Contact radius, m (contacts use it); equals radius unless given.
  bool operator==(const Sphere&) const = default;
};

/// Mass properties of a template at scale 1. When the deck gives them they are used as given;
/// otherwise they are computed from the union of the spheres (mass_properties.hpp).
struct MassProperties {
  double mass = 0.0;                 ///< kg
  double volume = 0.0;               ///< m^3 (0 when only mass was given)
  Vec3 centre_of_mass{0, 0, 0};      ///< m, in the template frame as written
  Vec3 principal_inertia{0, 0, 0};   ///< kg m^2, about the centre of mass
  /// Rotation from the principal frame to the template frame (columns = principal axes), as a
  /// unit quaternion w x y z. Identity when the template is already aligned, as EDEM expects.
  Quat principal_axes{1, 0, 0, 0};
  bool operator==(const MassProperties&) const = default;
};

enum class SizeDistributionKind { fixed, normal, lognormal, uniform, table };
enum class SizeScaling { radius, volume };
enum class SizeBasis { number, mass };

struct SizeTableEntry {
  double scale = 1.0;
  double fraction = 0.0;  ///< 0..1 (written as percent)
  bool operator==(const SizeTableEntry&) const = default;
};

/// The scale factor a particle is created with. It multiplies every sphere's radius and position
/// (scaling "radius"), or is the cube root of a volume factor (scaling "volume").
struct SizeDistribution {
  SizeDistributionKind kind = SizeDistributionKind::fixed;
  double mean = 1.0;  ///< fixed: the scale; normal/lognormal: mean of the scale factor itself
  double std = 0.0;   ///< normal/lognormal: standard deviation of the scale factor itself
  double min = 0.0;   ///< caps (normal, lognormal) or range (uniform); 0 = no lower cap
  double max = std::numeric_limits<double>::infinity();  ///< inf = no upper cap
  SizeScaling scaling = SizeScaling::radius;
  SizeBasis basis = SizeBasis::number;
  std::vector<SizeTableEntry> table;  ///< kind == table
  bool operator==(const SizeDistribution&) const = default;

  /// Smallest scale that can occur (EDEM's Rayleigh rule uses it): fixed = mean; uniform = min;
  /// table = smallest scale with a non-zero fraction; normal = mean - 3 std, not below the cap
  /// min when min > 0; lognormal = the -3 sigma quantile exp(mu - 3 sigma) of the underlying
  /// normal (sigma^2 = ln(1 + std^2/mean^2), mu = ln mean - sigma^2/2), not below min.
  double smallest_scale() const;
  /// Largest scale that can occur: as smallest_scale with + 3 std (normal), the +3 sigma quantile
  /// (lognormal), max (uniform), the largest table scale; never above the cap max.
  double largest_scale() const;
};

struct ParticleType {
  std::string name;
  std::string material;
  std::vector<Sphere> spheres;
  std::optional<MassProperties> mass_properties;  ///< as given in the deck; computed when absent
  SizeDistribution size;
  SourceLine source;
  bool operator==(const ParticleType&) const = default;
};

/// Prescribed motion of a geometry. Several may be stacked; each acts in [start, end).
struct Kinematic {
  enum class Kind { translation, rotation };
  Kind kind = Kind::translation;
  Vec3 velocity{0, 0, 0};        ///< translation: m/s
  Vec3 axis_point{0, 0, 0};      ///< rotation: a point on the axis, m (moves with earlier translations)
  Vec3 axis{0, 0, 1};            ///< rotation: unit axis
  double angular_velocity = 0;   ///< rotation: rad/s, right-handed about axis
  double start = 0.0;            ///< s
  double end = std::numeric_limits<double>::infinity();  ///< s
  SourceLine source;
  bool operator==(const Kinematic&) const = default;
};

/// A triangle mesh in SI, as read from STL (the file is kept for writing the deck back).
struct TriangleMesh {
  std::vector<Vec3> vertices;                  ///< m, shared vertices (welded on read)
  std::vector<std::array<int, 3>> triangles;   ///< indices into vertices, counter-clockwise = outward
  bool operator==(const TriangleMesh&) const = default;
};

struct Geometry {
  enum class Kind { plane, box, cylinder, mesh };
  std::string name;
  std::string material;
  Kind kind = Kind::plane;
  // plane
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 1};
  // box (a solid block; contacts on its outside)
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  // cylinder (a thin wall: a sphere touches it from inside or from outside)
  Vec3 base{0, 0, 0};
  Vec3 axis{0, 0, 1};
  double radius = 0.0;
  double height = 0.0;
  // mesh
  std::string file;          ///< as written in the deck (relative to the deck's folder)
  std::string unit = "m";    ///< length unit of the STL's coordinates
  TriangleMesh mesh;         ///< loaded, in SI
  std::vector<Kinematic> kinematics;
  SourceLine source;
  bool operator==(const Geometry&) const = default;
};

struct ExplicitParticle {
  std::string type;
  Vec3 position{0, 0, 0};          ///< centre of mass, m
  Quat orientation{1, 0, 0, 0};    ///< body (template) frame to world, unit
  Vec3 velocity{0, 0, 0};          ///< m/s
  Vec3 angular_velocity{0, 0, 0};  ///< rad/s, world frame
  double scale = 1.0;
  /// demcal extension: a fixed particle is not integrated; it stays where it is put, or moves
  /// rigidly with the geometry named by `follow` (its kinematics), and acts as infinitely heavy in
  /// contacts. Cluster boards (a board covered with particles of a bulk material) are made of these.
  bool fixed = false;
  std::string follow;  ///< geometry name whose motion a fixed particle follows; empty = none
  SourceLine source;
  bool operator==(const ExplicitParticle&) const = default;
};

struct Region {
  enum class Kind { box, cylinder };
  Kind kind = Kind::box;
  Vec3 min{0, 0, 0}, max{0, 0, 0};  ///< box
  Vec3 base{0, 0, 0};               ///< cylinder
  Vec3 axis{0, 0, 1};
  double radius = 0.0, height = 0.0;
  bool operator==(const Region&) const = default;
};

/// Creates particles of one type in a region, by number or by total mass, random orientation.
struct Factory {
  std::string type;
  std::optional<long> count;   ///< number of particles
  std::optional<double> mass;  ///< total mass, kg
  unsigned long seed = 1;
  Vec3 velocity{0, 0, 0};      ///< initial velocity, m/s
  Region region;
  SourceLine source;
  bool operator==(const Factory&) const = default;
};

struct TimeStep {
  /// Either a fixed time (s) or a fraction of the Rayleigh time step (0.2 = "20 %").
  bool is_fraction_of_rayleigh = true;
  double value = 0.2;
  bool operator==(const TimeStep&) const = default;
};

/// Gravity that turns: g(t) = R(axis, rate * (clamp(t, start, end) - start)) g, the deck's
/// gravity turned about `axis` (right-handed). A board tilted slowly about a hinge is the same,
/// seen from the board, as a fixed board under gravity turning the other way; the terms of that
/// turning frame (centrifugal, Coriolis) are below 1e-4 g at a few deg/s. Unlike a turning board
/// it needs no body to follow the board's turn, which a rolling law that opposes a body's own
/// spin (EDEM's standard one) resists (docs/virtual-tests.md, sliding).
struct GravityTurn {
  Vec3 axis{0, 1, 0};  ///< unit axis
  double rate = 0.0;   ///< rad/s; 0 = gravity does not turn
  double start = 0.0;  ///< s
  double end = 0.0;    ///< s, >= start
  bool active() const { return rate != 0.0 && end > start; }
  bool operator==(const GravityTurn&) const = default;
};

struct Simulation {
  Vec3 gravity{0, 0, -9.81};   ///< m/s^2, at t = 0 (and throughout unless gravity_turn turns it)
  GravityTurn gravity_turn;
  TimeStep time_step;
  double duration = 1.0;       ///< s
  double save_interval = 0.01; ///< s
  SourceLine source;
  bool operator==(const Simulation&) const = default;
};

struct Deck {
  std::string name;
  std::vector<Material> materials;
  std::vector<Interaction> interactions;
  Physics physics;
  std::vector<ParticleType> particle_types;
  std::vector<Geometry> geometries;
  std::vector<ExplicitParticle> particles;
  std::vector<Factory> factories;
  Simulation simulation;
  /// Folder the deck was read from (to resolve relative mesh files); not compared.
  struct Origin {
    std::string directory;
    std::string file;  ///< the deck file itself ("" when read from text or built in code)
    friend bool operator==(const Origin&, const Origin&) { return true; }
  } origin;

  const Material* material(const std::string& n) const;
  const ParticleType* particle_type(const std::string& n) const;
  const Interaction* interaction(const std::string& x, const std::string& y) const;
  Interaction* interaction(const std::string& x, const std::string& y);
  bool operator==(const Deck&) const = default;
};

}  // namespace demcal::io
