// The survey domain's variants by name: one table for the names, the default and the options.
#include <doctest/doctest.h>

#include "model/survey_domain_variant.hpp"

namespace auvplan::model {
namespace {

TEST_CASE("every variant's name reads back, its options say which fix, and repaired is the default") {
  CHECK(kSurveyDomainVariants.size() == 3);
  for (const SurveyDomainVariant v : kSurveyDomainVariants) {
    CAPTURE(std::string(name(v)));
    REQUIRE(survey_domain_variant(name(v)).has_value());
    CHECK(*survey_domain_variant(name(v)) == v);
    CHECK(variant_of(domain_options(v)) == v);
    CHECK(domain_options(v, true).comm_guard);
    CHECK_FALSE(domain_options(v).comm_guard);
  }
  CHECK(kDefaultSurveyDomainVariant == SurveyDomainVariant::Repaired);
  CHECK(domain_options(SurveyDomainVariant::Repaired).deadlock_free_repaired);
  CHECK(domain_options(SurveyDomainVariant::HasSurvey).deadlock_free);
  CHECK_FALSE(domain_options(SurveyDomainVariant::Original).has_survey());
  CHECK_FALSE(survey_domain_variant("deadlock_free").has_value());
  CHECK(survey_domain_variant_names() == "\"repaired\", \"has_survey\" or \"original\"");
}

TEST_CASE("only has_survey with data to hand over has a known loss") {
  CHECK(known_loss(SurveyDomainVariant::HasSurvey, true).find("has_survey") != std::string::npos);
  CHECK(known_loss(SurveyDomainVariant::HasSurvey, false).empty());
  CHECK(known_loss(SurveyDomainVariant::Repaired, true).empty());
  CHECK(known_loss(SurveyDomainVariant::Original, true).empty());
}

}  // namespace
}  // namespace auvplan::model
