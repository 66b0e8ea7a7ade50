// The servo-thread rule: once set up, a ProxyContact step allocates nothing, on either surface,
// with friction, the charge law and a property law on. Counts every operator new in this binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "tessera/mol/haptics/proxy_contact.hpp"
#include "tessera/mol/haptics/ses_surface.hpp"
#include "tessera/mol/haptics/sphere_union_surface.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace tessera::mol::haptics;

TEST(HapticServo, StepsDoNotAllocate) {
  // A small random-ish cluster: 3 × 3 × 3 atoms, 1.6 Å apart, radii 1.5-1.9 Å.
  std::vector<glm::dvec4> atoms;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) atoms.emplace_back(1.6 * i, 1.6 * j + 0.2 * i, 1.6 * k, 1.5 + 0.1 * ((i + 2 * j + k) % 5));
  std::vector<std::uint8_t> elements(atoms.size(), 6);
  std::vector<double> charges(atoms.size(), 0.0), values(atoms.size(), 0.0);
  for (std::size_t i = 0; i < atoms.size(); ++i) charges[i] = (i % 3) - 1.0, values[i] = double(i);
  const SphereUnionSurface vdw(atoms);
  const SesSurface ses(atoms, 1.4);
  for (const ContactSurface* surface : {static_cast<const ContactSurface*>(&vdw), static_cast<const ContactSurface*>(&ses)}) {
    HapticChargeParams q;
    q.cursor_charge = 0.5;
    q.attraction_gain = 0.5;
    ProxyContact contact(*surface, {}, q);
    contact.set_atom_elements(elements);
    contact.set_atom_charges(charges);
    contact.add_property_law(PropertyForceLaw(values, 0.0, 26.0, PropertyChannel::friction, 0.3));
    const glm::dvec3 centre(1.6, 1.8, 1.6);
    contact.reset(centre + glm::dvec3(0, 0, 12));
    const long before = allocations.load();
    int touching = 0;
    for (int i = 0; i < 3000; ++i) {
      const double t = 0.004 * i;
      // A hand circling the cluster at 4 Å from its centre: in and out of contact.
      const ContactSample s = contact.step(centre + 4.0 * glm::dvec3(std::cos(t), std::sin(t), 0.4 * std::sin(3 * t)));
      touching += s.in_contact;
    }
    EXPECT_EQ(allocations.load() - before, 0);
    EXPECT_GT(touching, 100);
  }
}
