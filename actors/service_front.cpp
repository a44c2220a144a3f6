#include "actors/service_front.hpp"

#include <caf/event_based_actor.hpp>
#include <caf/mailbox_element.hpp>
#include <caf/message_view.hpp>

namespace hemuro::actors {

namespace {

class ServiceFront : public caf::event_based_actor {
public:
  ServiceFront(caf::actor_config& cfg, std::shared_ptr<FrontCounters> counters)
    : caf::event_based_actor(cfg), counters_(std::move(counters)) {}

  caf::behavior make_behavior() override {
    set_down_handler([this](caf::down_msg& d) {
      if (backend_ && backend_.address() == d.source) backend_ = nullptr;
    });
    set_default_handler([this](caf::scheduled_actor*, caf::message_view& x) -> caf::result<caf::message> {
      const bool is_request = current_message_id().is_request();
      if (!backend_) {
        if (is_request) {
          counters_->refused.fetch_add(1, std::memory_order_relaxed);
          return caf::make_error(caf::sec::request_receiver_down);
        }
        counters_->dropped.fetch_add(1, std::memory_order_relaxed);
        return caf::message{};
      }
      auto sender = current_sender();
      auto mid = take_current_message_id();
      auto dest = caf::actor_cast<caf::strong_actor_ptr>(backend_);
      dest->enqueue(caf::make_mailbox_element(std::move(sender), mid, {}, x.move_content_to_message()), context());
      return caf::delegated<caf::message>{};
    });
    return {
      [this](backend_atom, const caf::actor& backend) {
        if (backend_) demonitor(backend_);
        backend_ = backend;
        if (backend_) monitor(backend_);
      },
    };
  }

private:
  std::shared_ptr<FrontCounters> counters_;
  void on_exit() override { backend_ = nullptr; }  // the backend may hold a handle to its front

  caf::actor backend_;
};

} // namespace

caf::actor spawn_service_front(caf::actor_system& sys, std::shared_ptr<FrontCounters> counters) {
  return sys.spawn<ServiceFront>(std::move(counters));
}

} // namespace hemuro::actors
