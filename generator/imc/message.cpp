#include "generator/imc/message.hpp"

#include <utility>

namespace auvplan::imc {

std::uint16_t Message::id() const {
  return std::visit([](const auto& m) { return std::remove_cvref_t<decltype(m)>::kId; }, value);
}

std::string_view Message::name() const {
  return std::visit([](const auto& m) { return std::remove_cvref_t<decltype(m)>::kName; }, value);
}

std::string_view message_name(std::uint16_t id) {
  std::string_view name;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((std::variant_alternative_t<I, MessageVariant>::kId == id
          ? (void)(name = std::variant_alternative_t<I, MessageVariant>::kName)
          : (void)0),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<MessageVariant>>{});
  return name;
}

// Written out: clang 14 recurses without end when it defaults the comparisons of these mutually recursive types.
bool Message::operator==(const Message& o) const {
  return value == o.value;
}
bool PlanManeuver::operator==(const PlanManeuver& o) const {
  return maneuver_id == o.maneuver_id && data == o.data && start_actions == o.start_actions &&
         end_actions == o.end_actions;
}
bool PlanTransition::operator==(const PlanTransition& o) const {
  return source_man == o.source_man && dest_man == o.dest_man && conditions == o.conditions && actions == o.actions;
}
bool PlanSpecification::operator==(const PlanSpecification& o) const {
  return plan_id == o.plan_id && description == o.description && vnamespace == o.vnamespace &&
         variables == o.variables && start_man_id == o.start_man_id && maneuvers == o.maneuvers &&
         transitions == o.transitions && start_actions == o.start_actions && end_actions == o.end_actions;
}

InlineMessage::InlineMessage() = default;
InlineMessage::InlineMessage(Message message) : message_(std::make_unique<Message>(std::move(message))) {}
InlineMessage::InlineMessage(const InlineMessage& other)
    : message_(other.message_ ? std::make_unique<Message>(*other.message_) : nullptr) {}
InlineMessage::InlineMessage(InlineMessage&& other) noexcept = default;
InlineMessage& InlineMessage::operator=(const InlineMessage& other) {
  if (this != &other) message_ = other.message_ ? std::make_unique<Message>(*other.message_) : nullptr;
  return *this;
}
InlineMessage& InlineMessage::operator=(InlineMessage&& other) noexcept = default;
InlineMessage::~InlineMessage() = default;

bool operator==(const InlineMessage& a, const InlineMessage& b) {
  if (!a.message_ || !b.message_) return !a.message_ && !b.message_;
  return *a.message_ == *b.message_;
}

}  // namespace auvplan::imc
