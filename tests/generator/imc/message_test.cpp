#include "generator/imc/message.hpp"

#include <doctest/doctest.h>

#include "sample_messages.hpp"

namespace auvplan::imc {
namespace {

TEST_CASE("a message knows its IMC id and name; ids name the messages auvplan knows") {
  const Message m = testing::sample_follow_path();
  CHECK(m.id() == 457);
  CHECK(m.name() == "FollowPath");
  CHECK(m.get_if<FollowPath>() != nullptr);
  CHECK(m.get_if<PopUp>() == nullptr);
  CHECK(message_name(551) == "PlanSpecification");
  CHECK(message_name(350) == "EstimatedState");
  CHECK(message_name(150) == "Heartbeat");
  CHECK(message_name(804) == "SetEntityParameters");
  CHECK(message_name(602) == "Map");
  CHECK(message_name(603) == "MapFeature");
  CHECK(message_name(604) == "MapPoint");
  CHECK(message_name(454).empty());  // Rows: an IMC message auvplan does not decode
  CHECK(message_name(0xFFFF).empty());
}

TEST_CASE("an inline message is a value: copies are deep, equality compares contents, none equals none") {
  PlanControl a;
  a.arg = Message(testing::sample_plan());
  PlanControl b = a;
  CHECK(a == b);
  REQUIRE(b.arg.has_value());
  CHECK(b.arg.get() != a.arg.get());  // its own copy
  PlanSpecification changed = *b.arg->get_if<PlanSpecification>();
  changed.plan_id = "other";
  b.arg = Message(changed);
  CHECK_FALSE(a == b);
  CHECK(a.arg->get_if<PlanSpecification>()->plan_id == "harbour_approach");
  CHECK(InlineMessage() == InlineMessage());
  CHECK_FALSE(InlineMessage() == a.arg);
  InlineMessage moved = std::move(b.arg);
  CHECK(moved.has_value());
}

TEST_CASE("bitfields combine and test by flag") {
  const PopUpFlags f = PopUpFlags::CurrentPosition | PopUpFlags::WaitAtSurface;
  CHECK(static_cast<int>(f) == 3);
  CHECK(has_flag(f, PopUpFlags::WaitAtSurface));
  CHECK_FALSE(has_flag(f, PopUpFlags::StationKeep));
}

}  // namespace
}  // namespace auvplan::imc
