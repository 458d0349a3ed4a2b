// The linear theory solved ahead on an idle-priority thread (study/theory.hpp, theory_ahead)
// against the same theory solved in place on two threads: the same numbers, bit for bit, and the
// same report line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <tdflutter/study/theory.hpp>

namespace {

using namespace tdflutter;

struct lines {
  std::vector<std::string> text;
  bool stop_requested() const { return false; }
  void on(const study::log_line& l) { text.push_back(l.text); }
};

TEST(theory_ahead, gives_the_theory_solved_in_place_bit_for_bit) {
  auto c = study::paper_case("flat_plate");
  c.threads = 2;
  study::theory_ahead ahead(c);
  ASSERT_TRUE(ahead.started());
  lines in_place, later;
  const auto a = study::linear_theory(c, in_place);
  const auto b = ahead.take(c, later);
  EXPECT_EQ(a.kb_at_case_sigma, b.kb_at_case_sigma);
  EXPECT_EQ(a.kb_at_least_stable, b.kb_at_least_stable);
  EXPECT_EQ(a.least_stable_sigma_deg, b.least_stable_sigma_deg);
  EXPECT_EQ(a.row.reduced_frequency, b.row.reduced_frequency);
  EXPECT_EQ(a.row.sigma_rad, b.row.sigma_rad);
  for (std::size_t n = 0; n < c.frequency_domain.reduced_frequencies.size(); ++n)
    for (const double sigma : {0.0, 90.0, 180.0, 187.5, 270.0}) EXPECT_EQ(a.moment(n, sigma), b.moment(n, sigma));
  EXPECT_EQ(in_place.text, later.text);
  EXPECT_NEAR(a.kb_at_case_sigma, 1.1545, 5e-5);  // README: the theory's crossing at 180 deg
}

TEST(theory_ahead, does_not_start_where_the_theory_does_not_apply) {
  const auto rotor = study::paper_case("sstf_rotor");
  EXPECT_FALSE(study::theory_ahead(rotor).started());
}

}  // namespace

namespace {

// A theory whose result nobody will take stops at its next solve, so that a stopped analysis does
// not wait for the whole of it; an untaken theory_ahead is destroyed without taking it.
TEST(theory_ahead, an_abandoned_theory_ends_at_its_next_solve) {
  const auto c = study::paper_case("flat_plate");
  const std::atomic<bool> abandoned{true};
  EXPECT_THROW((void)study::detail::solve_linear_theory(c, 1, &abandoned), study::detail::theory_abandoned);
  { const study::theory_ahead untaken(c); }
  SUCCEED();
}

}  // namespace
