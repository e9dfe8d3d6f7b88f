// System's public face: construction, stepping and read-only accessors (see solver.hpp).
#include <cmath>
#include <cstring>

#include "engine/system_impl.hpp"

namespace demcal::refsolver {

System::System(const io::Deck& deck, const Options& options) : impl_(std::make_unique<Impl>()) {
  impl_->build(deck, options);
}
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;
System::~System() = default;

void System::step() { impl_->step(); }
double System::time() const { return impl_->t; }
long System::step_count() const { return impl_->steps; }
double System::time_step() const { return impl_->dt; }
double System::duration() const { return impl_->duration; }
double System::save_interval() const { return impl_->save_interval; }
const State& System::state() const { return impl_->st; }
std::size_t System::body_count() const { return impl_->st.body_count(); }
std::size_t System::sphere_count() const { return impl_->st.sphere_count(); }
long System::id(std::size_t b) const { return impl_->st.body_constants.id[b]; }
const std::string& System::type_name(std::size_t b) const {
  return impl_->type_names[impl_->st.body_constants.type[b]];
}
Vec3 System::position(std::size_t b) const { return impl_->st.bodies.position[b]; }
Quat System::orientation(std::size_t b) const {
  return (impl_->st.bodies.orientation[b] * impl_->st.body_constants.principal_axes[b].conjugate())
      .normalized();
}
Vec3 System::velocity(std::size_t b) const { return impl_->st.bodies.velocity[b]; }
Vec3 System::angular_velocity(std::size_t b) const {
  return impl_->st.bodies.angular_velocity[b];
}
double System::kinetic_energy() const { return impl_->kinetic_energy(); }
Vec3 System::angular_momentum() const {
  Vec3 L = Vec3::Zero();
  const State& s = impl_->st;
  for (std::size_t b = 0; b < s.body_count(); ++b)
    if (!s.body_constants.fixed[b])
      L += s.bodies.orientation[b] * s.bodies.angular_momentum[b] +
         s.body_constants.mass[b] * s.bodies.position[b].cross(s.bodies.velocity[b]);
  return L;
}
long System::contact_count() const { return impl_->contacts_last; }
const std::vector<std::string>& System::type_names() const { return impl_->type_names; }
const io::Deck& System::deck() const { return impl_->deck; }
const Walls& System::walls() const { return impl_->walls; }
const Summary& System::summary() const { return impl_->summary; }

Frame System::frame() const {
  Frame f;
  f.t = time();
  const std::size_t n = body_count();
  f.bodies.resize(n);
  for (std::size_t b = 0; b < n; ++b) {
    BodySample& s = f.bodies[b];
    s.id = id(b);
    s.type = impl_->st.body_constants.type[b];
    const Vec3 x = position(b), v = velocity(b), w = angular_velocity(b);
    const Quat q = orientation(b);
    s.position = {x.x(), x.y(), x.z()};
    s.orientation = {q.w(), q.x(), q.y(), q.z()};
    s.velocity = {v.x(), v.y(), v.z()};
    s.angular_velocity = {w.x(), w.y(), w.z()};
  }
  return f;
}

std::vector<BodyShape> System::shapes() const {
  const State& s = impl_->st;
  std::vector<BodyShape> out(body_count());
  for (std::size_t b = 0; b < out.size(); ++b) {
    BodyShape& sh = out[b];
    sh.id = s.body_constants.id[b];
    sh.type = s.body_constants.type[b];
    sh.scale = s.body_constants.scale[b];
    sh.mass = s.body_constants.mass[b];
    const Quat& pa = s.body_constants.principal_axes[b];  // principal -> template
    const int first = s.body_constants.first_sphere[b];
    for (int k = first; k < first + s.body_constants.sphere_count[b]; ++k) {
      const Vec3 o = pa * s.sphere_constants.offset[k];
      sh.spheres.push_back({{o.x(), o.y(), o.z()}, s.sphere_constants.radius[k],
                            s.sphere_constants.contact_radius[k]});
    }
  }
  return out;
}

namespace {
void fnv(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
}
}  // namespace

std::uint64_t state_hash(const State& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const std::size_t n = s.body_count();
  for (std::size_t b = 0; b < n; ++b) {
    fnv(h, s.bodies.position[b].data(), 3 * sizeof(double));
    fnv(h, s.bodies.velocity[b].data(), 3 * sizeof(double));
    fnv(h, s.bodies.orientation[b].coeffs().data(), 4 * sizeof(double));
    fnv(h, s.bodies.angular_momentum[b].data(), 3 * sizeof(double));
  }
  return h;
}

const Frame* Trajectory::nearest(double t) const {
  const Frame* best = nullptr;
  for (const auto& f : frames)
    if (!best || std::abs(f.t - t) < std::abs(best->t - t)) best = &f;
  return best;
}

}  // namespace demcal::refsolver
