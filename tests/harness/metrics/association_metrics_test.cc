#include "harness/metrics/association_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace salsa::harness {
namespace {

TEST(AssociationMetrics, CountsObservationsAgainstTheirLandmarksLabel) {
  const std::vector<LabelledObservation> obs = {
      {0, "poster_a"},  // creates landmark 0
      {0, "poster_a"},  // correct
      {1, "fridge"},    // creates landmark 1
      {0, "fridge"},    // error: landmark 0 is poster_a
      {1, "fridge"},    // correct
      {-1, "books"},    // unassociated
      {0, "poster_a"},  // correct
  };
  const auto labels = MajorityLabels(obs);
  const AssociationMetrics m = ComputeAssociationMetrics(obs, labels);
  EXPECT_EQ(m.landmark_initialisations, 2);
  EXPECT_EQ(m.correct_associations, 3);
  EXPECT_EQ(m.association_errors, 1);
  EXPECT_EQ(m.unassociated_observations, 1);
  EXPECT_DOUBLE_EQ(m.association_error_frac, 0.25);
}

TEST(AssociationMetrics, TheErrorFractionIsNaNWithoutAssociations) {
  const std::vector<LabelledObservation> obs = {{0, "poster_a"}, {-1, "none"}};
  const AssociationMetrics m = ComputeAssociationMetrics(obs, MajorityLabels(obs));
  EXPECT_TRUE(std::isnan(m.association_error_frac));
}

TEST(AssociationMetrics, AnObservationOfNothingOnANonObjectLandmarkIsConsistent) {
  const std::vector<LabelledObservation> obs = {{2, "none"}, {2, "none"}, {2, "poster_a"}};
  const AssociationMetrics m = ComputeAssociationMetrics(obs, MajorityLabels(obs));
  EXPECT_EQ(m.correct_associations, 1);
  EXPECT_EQ(m.association_errors, 1);
}

TEST(AssociationMetrics, ALandmarkWithoutALabelIsAnError) {
  EXPECT_THROW(ComputeAssociationMetrics({{5, "none"}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::harness
