#pragma once
// The revisit planner (section 5-1-2, figure 5-4). Contacts are clustered by position and direction: agglomerative,
// always merging the two clusters with the nearest centroids whose union still has (i) headings within the maximum
// angle of each other, (ii) an extent along the mean heading of at most the maximum cluster length and (iii) an
// extent across it, each contact widened by its own uncertainty, of at most the sonar swath. Each cluster becomes a
// revisit area crossed straight along its mean heading, from an entry to an exit waypoint (a run-in of the largest
// contact uncertainty plus one turning radius before the first contact and after the last).
//
// Uncertainty after a revisit (the value assigned by transit_revisit). The thesis uses the contacts' average
// uncertainty as a place-holder. Here each re-observed contact is treated as an independent position measurement
// with Gaussian error of standard deviation u_i / 3 (u_i its 3-sigma uncertainty); the minimum-variance fix from n
// such measurements is the information-weighted one, 1 / sigma^2 = sum 1 / sigma_i^2, so
//     u_fix = (sum_i u_i^-2)^(-1/2)    (u_fix = 0 if some u_i = 0),
// which is never above the smallest u_i (one good contact is as good as it gets alone, more contacts help) and
// never above the average. The vehicle's own prior is ignored, which can only overestimate the result. The value
// assigned is u_fix plus the growth from the last contact to the exit and along the path from the exit to `to`.
#include <vector>

#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

struct ContactCluster {
  std::vector<std::size_t> members;  // indices into the contact list, ascending
  double heading_rad = 0.0;          // circular mean of the members' headings
};

std::vector<ContactCluster> cluster_contacts(const std::vector<Contact>& contacts, double max_length_m,
                                             double max_angle_rad, double max_width_m);

double fused_uncertainty_m(const std::vector<double>& contact_uncertainties_m);

RevisitArea revisit_area(const ContactCluster& cluster, const Mission& mission, const std::string& name);

// The mission's contacts clustered into revisit areas r0, r1, ...
std::vector<RevisitArea> revisit_areas(const Mission& mission);

// The move from -> to through `area`: Dubins into its entry, the straight crossing, Dubins from its exit; the
// uncertainty it leaves at `to` (the fused fix plus the growth after the last contact).
Move revisit_move(const SurveyLayout& layout, const RevisitArea& area, const std::string& from, const std::string& to,
                  const Mission& mission);

// Fills layout.revisit_areas (r0, r1, ...) and layout.revisits.
void plan_revisits(SurveyLayout& layout, const Mission& mission);

}  // namespace auvplan::generator
