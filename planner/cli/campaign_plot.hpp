#pragma once
// The campaign's plot (campaign.svg): per mission, the mean coverage (with its 95 % interval, mean +- 1.96 standard
// errors) and the rate of full runs (with its exact Clopper-Pearson 95 % interval) against the variations, in the
// tables' order. The x labels name only what varies over the campaign.
#include <string>
#include <vector>

#include "planner/cli/campaign_results.hpp"

namespace auvplan::cli {

std::string campaign_svg(const std::vector<CellRow>& rows);

}  // namespace auvplan::cli
