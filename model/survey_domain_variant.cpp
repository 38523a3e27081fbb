#include "model/survey_domain_variant.hpp"

#include <utility>

namespace auvplan::model {
namespace {

constexpr std::array<std::pair<SurveyDomainVariant, std::string_view>, 3> kNames{{
    {SurveyDomainVariant::Repaired, "repaired"},
    {SurveyDomainVariant::HasSurvey, "has_survey"},
    {SurveyDomainVariant::Original, "original"},
}};

}  // namespace

std::string_view name(SurveyDomainVariant variant) {
  for (const auto& [v, n] : kNames) {
    if (v == variant) return n;
  }
  return "?";
}

std::optional<SurveyDomainVariant> survey_domain_variant(std::string_view text) {
  for (const auto& [v, n] : kNames) {
    if (n == text) return v;
  }
  return std::nullopt;
}

std::string survey_domain_variant_names() {
  std::string out;
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == kNames.size() ? " or " : ", ") + ("\"" + std::string(kNames[i].second) + "\"");
  }
  return out;
}

SurveyDomainOptions domain_options(SurveyDomainVariant variant, bool comm_guard) {
  SurveyDomainOptions o;
  o.deadlock_free = variant == SurveyDomainVariant::HasSurvey;
  o.deadlock_free_repaired = variant == SurveyDomainVariant::Repaired;
  o.comm_guard = comm_guard;
  return o;
}

SurveyDomainVariant variant_of(const SurveyDomainOptions& options) {
  if (options.deadlock_free_repaired) return SurveyDomainVariant::Repaired;
  if (options.deadlock_free) return SurveyDomainVariant::HasSurvey;
  return SurveyDomainVariant::Original;
}

std::string known_loss(SurveyDomainVariant variant, bool data_handover) {
  if (variant != SurveyDomainVariant::HasSurvey || !data_handover) return "";
  return "the has_survey domain forbids the final transit that hands the data over (its target has no leg left to "
         "survey; docs/verification.md, loss check): generator.domain \"repaired\" keeps that transit";
}

}  // namespace auvplan::model
