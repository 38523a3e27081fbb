#pragma once
// The survey domain's deadlock fix by name: the choice a mission makes (generator.domain) and `auvplan domain
// --domain NAME` prints. One table, so the names, the default and the options never disagree.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "model/survey_domain.hpp"

namespace auvplan::model {

enum class SurveyDomainVariant {
  Repaired,   // deadlock_free_repaired: loss-free wherever the loss check decided (docs/verification.md)
  HasSurvey,  // deadlock_free: the thesis's fix (section 6-2); forbids the final hand-over transit (table 6-2, 4)
  Original,   // appendix B without a fix: the thesis's deadlock (figure 6-10) remains
};

inline constexpr std::array<SurveyDomainVariant, 3> kSurveyDomainVariants{
    SurveyDomainVariant::Repaired, SurveyDomainVariant::HasSurvey, SurveyDomainVariant::Original};

// The default of missions and of `auvplan domain`: the only fix the verifier found both deadlock-free and loss-free
// (the hand-over problem and appendix C); has_survey loses every plan that ends with a data hand-over.
inline constexpr SurveyDomainVariant kDefaultSurveyDomainVariant = SurveyDomainVariant::Repaired;

// "repaired", "has_survey", "original".
std::string_view name(SurveyDomainVariant variant);
std::optional<SurveyDomainVariant> survey_domain_variant(std::string_view name);
// What the valid names are, for error messages: "\"repaired\", \"has_survey\" or \"original\"".
std::string survey_domain_variant_names();

SurveyDomainOptions domain_options(SurveyDomainVariant variant, bool comm_guard = false);
// The variant of a set of options (deadlock_free_repaired wins over deadlock_free, as in has_survey()).
SurveyDomainVariant variant_of(const SurveyDomainOptions& options);

// Why a problem may be unsolvable in this variant although the original domain solves it, or "": has_survey with
// data to hand over (every plan must end with the hand-over transit, which has_survey forbids).
std::string known_loss(SurveyDomainVariant variant, bool data_handover);

}  // namespace auvplan::model
