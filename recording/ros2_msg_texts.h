// Internal: the embedded .msg texts, generated at configure time by
// recording/embed_msg_texts.cmake into the build tree (ros2_msg_texts.cc).
#pragma once

#include <cstddef>
#include <string_view>

namespace coopnav::recording::internal {

struct MsgText {
  std::string_view name;  // "pkg/msg/Name"
  std::string_view text;  // the .msg file, verbatim
};

extern const MsgText kMsgTexts[];
extern const size_t kMsgTextCount;

}  // namespace coopnav::recording::internal
