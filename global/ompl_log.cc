#include "global/ompl_log.h"

#include <spdlog/spdlog.h>

#include <memory>
#include <mutex>
#include <ompl/util/Console.h>
#include <string>
#include <utility>

namespace coopnav::global {
namespace {

OmplLogLevel FromOmpl(ompl::msg::LogLevel level) {
  switch (level) {
    case ompl::msg::LOG_DEV2:
    case ompl::msg::LOG_DEV1:
    case ompl::msg::LOG_DEBUG: return OmplLogLevel::kDebug;
    case ompl::msg::LOG_INFO: return OmplLogLevel::kInfo;
    case ompl::msg::LOG_WARN: return OmplLogLevel::kWarn;
    default: return OmplLogLevel::kError;
  }
}

ompl::msg::LogLevel ToOmpl(OmplLogLevel level) {
  switch (level) {
    case OmplLogLevel::kDebug: return ompl::msg::LOG_DEBUG;
    case OmplLogLevel::kInfo: return ompl::msg::LOG_INFO;
    case OmplLogLevel::kWarn: return ompl::msg::LOG_WARN;
    case OmplLogLevel::kError: return ompl::msg::LOG_ERROR;
  }
  return ompl::msg::LOG_WARN;
}

class CallbackOutputHandler final : public ompl::msg::OutputHandler {
 public:
  explicit CallbackOutputHandler(OmplLogCallback callback) : callback_(std::move(callback)) {}
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (callback_) callback_(FromOmpl(level), text);
  }

 private:
  OmplLogCallback callback_;
};

// OMPL keeps a raw pointer to the handler: it must outlive every OMPL call, hence static storage.
std::mutex g_handler_mutex;
std::unique_ptr<CallbackOutputHandler> g_handler;

}  // namespace

void InstallOmplLogCallback(OmplLogCallback callback, OmplLogLevel min_level) {
  std::lock_guard lock(g_handler_mutex);
  auto handler = std::make_unique<CallbackOutputHandler>(std::move(callback));
  ompl::msg::useOutputHandler(handler.get());
  ompl::msg::setLogLevel(ToOmpl(min_level));
  g_handler = std::move(handler);  // the previous handler is no longer referenced by OMPL
}

void InstallOmplLogToSpdlog(OmplLogLevel min_level) {
  InstallOmplLogCallback(
      [](OmplLogLevel level, std::string_view text) {
        switch (level) {
          case OmplLogLevel::kDebug: spdlog::debug("ompl: {}", text); break;
          case OmplLogLevel::kInfo: spdlog::info("ompl: {}", text); break;
          case OmplLogLevel::kWarn: spdlog::warn("ompl: {}", text); break;
          case OmplLogLevel::kError: spdlog::error("ompl: {}", text); break;
        }
      },
      min_level);
}

}  // namespace coopnav::global
