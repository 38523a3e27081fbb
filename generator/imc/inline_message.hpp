#pragma once
// A field of type "message": one message of any kind, or none (IMC writes the id 0xFFFF for none). A value type
// (copies deep-copy); defined once Message is complete (message.cpp).
#include <memory>

namespace auvplan::imc {

struct Message;

class InlineMessage {
 public:
  InlineMessage();
  InlineMessage(Message message);  // NOLINT(google-explicit-constructor): a message field holds a message
  InlineMessage(const InlineMessage& other);
  InlineMessage(InlineMessage&& other) noexcept;
  InlineMessage& operator=(const InlineMessage& other);
  InlineMessage& operator=(InlineMessage&& other) noexcept;
  ~InlineMessage();

  bool has_value() const { return message_ != nullptr; }
  // The message; has_value() must hold.
  const Message& operator*() const { return *message_; }
  const Message* operator->() const { return message_.get(); }
  const Message* get() const { return message_.get(); }

  friend bool operator==(const InlineMessage& a, const InlineMessage& b);

 private:
  std::unique_ptr<Message> message_;
};

}  // namespace auvplan::imc
