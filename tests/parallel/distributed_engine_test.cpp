// The distributed engine on one rank (no MPI needed): the same bits as the
// single-process engine, and its building blocks (domains, particle records).
#include "parallel/distributed_bisection.hpp"
#include "parallel/distributed_simulation.hpp"
#include "parallel/domain_decomposition.hpp"
#include "parallel/id_index.hpp"
#include "parallel/particle_record.hpp"

#include "distributed_run.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hvisim {
namespace {

using parallel::DomainBox;

TEST(Domains, BisectionTilesSpaceAndBalancesTheCounts) {
  const BuiltSystem sys = build_system(testing::small_impact(BondModel::brittle));
  const ParticleState& s = sys.state;
  for (int ranks : {1, 2, 3, 4, 7}) {
    const std::vector<DomainBox> boxes = parallel::bisect_domains(s, ranks);
    ASSERT_EQ(boxes.size(), static_cast<std::size_t>(ranks));
    std::vector<std::size_t> count(boxes.size(), 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      int holders = 0;
      for (const DomainBox& b : boxes) holders += b.contains(s.x_m[i], s.y_m[i], s.z_m[i]);
      EXPECT_EQ(holders, 1) << "particle " << i << " with " << ranks << " ranks";
      ++count[static_cast<std::size_t>(parallel::owner_of(boxes, s.x_m[i], s.y_m[i], s.z_m[i]))];
    }
    // Cuts fall on lattice planes (ties go to one side): each domain within a few
    // planes' worth (about 15 % here) of its share.
    const double share = static_cast<double>(s.size()) / ranks;
    for (std::size_t c : count) EXPECT_NEAR(static_cast<double>(c), share, 0.15 * share) << ranks << " ranks";
    // Far away, in any direction, there is still an owner.
    const double far = 1e3;
    EXPECT_NO_THROW(parallel::owner_of(boxes, far, -far, far));
  }
  EXPECT_THROW(parallel::owner_of(parallel::bisect_domains(s, 2), std::nan(""), 0, 0), std::runtime_error);
  EXPECT_THROW(parallel::bisect_domains(s, 0), std::invalid_argument);
}

void expect_same_boxes(const std::vector<DomainBox>& a, const std::vector<DomainBox>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t r = 0; r < a.size(); ++r)
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(a[r].lo[axis], b[r].lo[axis]) << "box " << r << ", axis " << axis;
      EXPECT_EQ(a[r].hi[axis], b[r].hi[axis]) << "box " << r << ", axis " << axis;
    }
}

TEST(Domains, TheDistributedBisectionCutsTheSameBoxes) {
  // A lattice (many particles on each plane) and a scattered cloud (every coordinate
  // its own): the plane search must find bisect_domains' cuts in both.
  BuiltSystem sys = build_system(testing::small_impact(BondModel::brittle));
  ParticleState cloud = sys.state;
  std::uint64_t h = 12345;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    for (double* v : {&cloud.x_m[i], &cloud.y_m[i], &cloud.z_m[i]}) {
      h = h * 6364136223846793005ull + 1442695040888963407ull;
      *v += 1e-3 * static_cast<double>(h >> 11) / 9007199254740992.0;
    }
  for (const ParticleState* s : {&sys.state, &cloud})
    for (int domains : {1, 2, 3, 4, 7, 16}) {
      SCOPED_TRACE(domains);
      expect_same_boxes(parallel::bisect_domains_distributed(parallel::Communicator::self(), s->x_m, s->y_m,
                                                             s->z_m, domains),
                        parallel::bisect_domains(*s, domains));
    }
  // No particles at all: boxes that still tile space.
  const std::vector<double> none;
  const auto empty =
      parallel::bisect_domains_distributed(parallel::Communicator::self(), none, none, none, 3);
  expect_same_boxes(empty, parallel::bisect_domains(ParticleState{}, 3));
}

TEST(Domains, NearRanksHoldEveryBoxWithinReachOfAnOwnedParticle) {
  const BuiltSystem sys = build_system(testing::small_impact(BondModel::brittle));
  const ParticleState& s = sys.state;
  const std::vector<DomainBox> boxes = parallel::bisect_domains(s, 7);
  const double reach_m = 2.5 * sys.table.r0_m;
  std::vector<std::vector<int>> near(boxes.size());
  for (int r = 0; r < 7; ++r) near[static_cast<std::size_t>(r)] = parallel::ranks_within(boxes, r, reach_m);
  const auto holds = [](const std::vector<int>& list, int r) {
    return std::find(list.begin(), list.end(), r) != list.end();
  };
  std::size_t tested = 0;
  for (int a = 0; a < 7; ++a) {
    EXPECT_FALSE(holds(near[static_cast<std::size_t>(a)], a));
    for (int b = 0; b < 7; ++b)  // symmetric
      EXPECT_EQ(holds(near[static_cast<std::size_t>(a)], b), holds(near[static_cast<std::size_t>(b)], a));
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int owner = parallel::owner_of(boxes, s.x_m[i], s.y_m[i], s.z_m[i]);
    for (int r = 0; r < 7; ++r)
      if (r != owner && boxes[static_cast<std::size_t>(r)].distance_squared(s.x_m[i], s.y_m[i], s.z_m[i]) <
                            reach_m * reach_m) {
        EXPECT_TRUE(holds(near[static_cast<std::size_t>(owner)], r)) << "particle " << i << ", rank " << r;
        ++tested;
      }
  }
  EXPECT_GT(tested, 0u);
  // Two domains touch: each is the other's near rank.
  const std::vector<DomainBox> two = parallel::bisect_domains(s, 2);
  EXPECT_EQ(parallel::ranks_within(two, 0, reach_m), std::vector<int>{1});
}

TEST(Domains, DistanceToABoxIsZeroInsideAndEuclideanOutside) {
  const double inf = std::numeric_limits<double>::infinity();
  const DomainBox b{{0, 0, -inf}, {1, 2, inf}};
  EXPECT_EQ(b.distance_squared(0.5, 1, 7), 0.0);
  EXPECT_DOUBLE_EQ(b.distance_squared(-3, 6, 0), 9.0 + 16.0);
  EXPECT_TRUE(b.contains(0, 0, 0));
  EXPECT_FALSE(b.contains(1, 0, 0));  // half-open: the upper face belongs to the next box
}

TEST(IdIndex, FindsEveryIdAndNothingElse) {
  std::vector<std::uint64_t> ids;
  for (std::uint64_t k = 0; k < 5000; ++k) ids.push_back(k * k * 7919 + 3);  // sparse, unordered hashes
  parallel::IdIndex index;
  index.build(ids);
  for (std::size_t k = 0; k < ids.size(); ++k) EXPECT_EQ(index.find(ids[k]), k);
  EXPECT_EQ(index.find(4), parallel::IdIndex::kAbsent);
  EXPECT_EQ(index.find(ids.back() + 1), parallel::IdIndex::kAbsent);
  index.build({});
  EXPECT_EQ(index.find(3), parallel::IdIndex::kAbsent);
}

TEST(ParticleRecords, AssemblingTheRecordsOfASystemGivesItBack) {
  Scenario scenario = testing::small_impact(BondModel::ductile);
  BuiltSystem sys = build_system(scenario);
  sys.bonds.enable_plasticity();
  sys.bonds.enable_cavitation_damage();
  sys.bonds.plastic_m[5] = 1e-7;
  sys.bonds.plastic_heat_J[3] = 2e-9;
  sys.bonds.cavitation_damage_s[17] = 3e-9;
  sys.bonds.intact_mask[7] = 0x0f0;
  const std::vector<std::uint64_t> ids = parallel::partner_ids_of(sys.state, sys.bonds);
  std::vector<parallel::ParticleRecord> records;
  for (std::size_t i = sys.state.size(); i-- > 0;)  // reversed: assemble sorts by id
    records.push_back(parallel::make_record(sys.state, sys.bonds, ids, i));
  const parallel::AssembledSystem back =
      parallel::assemble(parallel::from_bytes<parallel::ParticleRecord>(parallel::to_bytes(records)),
                         {.plastic = true, .cavitation_damage = true});
  EXPECT_EQ(back.state.id, sys.state.id);
  EXPECT_EQ(back.state.x_m, sys.state.x_m);
  EXPECT_EQ(back.state.vz_m_per_s, sys.state.vz_m_per_s);
  EXPECT_EQ(back.state.body, sys.state.body);
  EXPECT_EQ(back.state.material, sys.state.material);
  EXPECT_EQ(back.bonds.partner, sys.bonds.partner);
  EXPECT_EQ(back.bonds.intact_mask, sys.bonds.intact_mask);
  EXPECT_EQ(back.bonds.plastic_m, sys.bonds.plastic_m);
  EXPECT_EQ(back.bonds.plastic_heat_J, sys.bonds.plastic_heat_J);
  EXPECT_EQ(back.bonds.cavitation_damage_s, sys.bonds.cavitation_damage_s);
  records.pop_back();  // particle 0 is gone: its partners' slots cannot be mapped
  EXPECT_THROW(parallel::assemble(records, {.plastic = true}), std::runtime_error);
  std::vector<std::byte> cut = parallel::to_bytes(records);
  cut.pop_back();
  EXPECT_THROW(parallel::from_bytes<parallel::ParticleRecord>(cut), std::runtime_error);
}

TEST(ParticleRecords, APartKeepsItsPartnersAsTheirRowsInTheWholeSystem) {
  const BuiltSystem sys = build_system(testing::small_impact(BondModel::brittle));
  const std::vector<std::uint64_t> ids = parallel::partner_ids_of(sys.state, sys.bonds);
  std::vector<parallel::ParticleRecord> records;  // every third particle, in reverse
  for (std::size_t i = sys.state.size(); i-- > 0;)
    if (i % 3 == 1) records.push_back(parallel::make_record(sys.state, sys.bonds, ids, i));
  const parallel::AssembledSystem part = parallel::assemble_part(records, {});
  ASSERT_EQ(part.state.size(), records.size());
  for (std::size_t k = 0; k < part.state.size(); ++k) {
    const std::size_t i = 3 * k + 1;  // build_system numbers ids as storage indices
    ASSERT_EQ(part.state.id[k], i);
    EXPECT_EQ(part.state.x_m[k], sys.state.x_m[i]);
    for (int b = 0; b < kMaxBondsPerParticle; ++b) EXPECT_EQ(part.bonds.of(k)[b], sys.bonds.of(i)[b]);
    EXPECT_EQ(part.bonds.intact_mask[k], sys.bonds.intact_mask[i]);
  }
}

TEST(DistributedEngine, OneRanksOwnedPartIsTheWholeSystem) {
  const BuiltSystem sys = build_system(testing::small_impact(BondModel::brittle));
  const parallel::DistributedSimulation sim(parallel::Communicator::self(), sys.state, sys.bonds, sys.table,
                                            1e-10, 0.2);
  ASSERT_TRUE(sim.ids_are_rows());
  const parallel::AssembledSystem part = sim.owned_part();
  EXPECT_EQ(part.state.id, sys.state.id);
  EXPECT_EQ(part.bonds.partner, sys.bonds.partner);
  ParticleState renumbered = sys.state;
  for (auto& id : renumbered.id) ++id;  // ids no longer rows: no shared files from this system
  const parallel::DistributedSimulation other(parallel::Communicator::self(), renumbered, sys.bonds,
                                              sys.table, 1e-10, 0.2);
  EXPECT_FALSE(other.ids_are_rows());
  EXPECT_THROW((void)other.owned_part(), std::logic_error);
}

TEST(DistributedEngine, OneRankGivesTheSingleProcessBitsForBrittleAndDuctileBonds) {
  for (BondModel bond : {BondModel::brittle, BondModel::ductile}) {
    const testing::ComparedRuns r =
        testing::run_both(testing::small_impact(bond), 300, parallel::Communicator::self());
    EXPECT_GT(r.serial_broken, 0u);
    EXPECT_GT(r.redistributions, 0u);
    EXPECT_EQ(r.ghosts, 0u);
    EXPECT_EQ(r.distributed_checksum, r.serial_checksum);
    EXPECT_EQ(r.streamed_checksum, r.serial_checksum);
    EXPECT_EQ(r.distributed_broken, r.serial_broken);
    EXPECT_NEAR(r.distributed_audit.total_J, r.serial_audit.total_J,
                testing::kAuditRelativeTolerance * std::abs(r.serial_audit.total_J));
    EXPECT_EQ(r.distributed_audit.bonds_intact, r.serial_audit.bonds_intact);
  }
}

TEST(DistributedEngine, OneRankGivesTheSingleProcessBitsForTheDeviatoricBond) {
  const testing::ComparedRuns r =
      testing::run_both(testing::deviatoric_small_impact(), 300, parallel::Communicator::self());
  EXPECT_GT(r.serial_broken, 0u);
  EXPECT_GT(r.plastic_slots, 0u);
  EXPECT_GT(r.damaged_slots, 0u);
  EXPECT_GT(r.redistributions, 0u);
  EXPECT_EQ(r.distributed_checksum, r.serial_checksum);
  EXPECT_EQ(r.streamed_checksum, r.serial_checksum);
  EXPECT_TRUE(r.same_bond_state);
  EXPECT_EQ(r.distributed_broken, r.serial_broken);
  EXPECT_NEAR(r.distributed_audit.total_J, r.serial_audit.total_J,
              testing::kAuditRelativeTolerance * std::abs(r.serial_audit.total_J));
}

}  // namespace
}  // namespace hvisim
