#include "mlei/session/channel.hpp"

#include <utility>

namespace mlei::session {

namespace {

class InProcess : public Channel {
 public:
  explicit InProcess(Session session) : session_(std::move(session)) {}
  nlohmann::json call(const nlohmann::json& request) override {
    return nlohmann::json::parse(session_.handle(request.dump()));
  }
  void close() override {}

 private:
  Session session_;
};

}  // namespace

std::unique_ptr<Channel> open_in_process(const std::filesystem::path& dir, const SessionConfig& config) {
  return std::make_unique<InProcess>(Session::create(dir, config));
}

}  // namespace mlei::session
