#include "server/retargeter_service.h"

#include "absl/strings/str_cat.h"
#include "server/proto_convert.h"
#include "server/session_validation.h"

namespace aura::server {
namespace {

// Finishes a unary call with `status` and returns its reactor.
grpc::ServerUnaryReactor* Answer(grpc::CallbackServerContext* context, grpc::Status status) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(std::move(status));
  return reactor;
}

}  // namespace

grpc::ServerUnaryReactor* RetargeterService::ListCharacters(grpc::CallbackServerContext* context,
                                                            const v1::ListCharactersRequest*,
                                                            v1::ListCharactersResponse* response) {
  if (grpc::Status s = env_.auth->Check(context->client_metadata()); !s.ok()) {
    return Answer(context, s);
  }
  for (const auto& [name, model] : env_.registry->characters()) {
    SummaryToProto(*model, response->add_characters());
  }
  return Answer(context, grpc::Status::OK);
}

grpc::ServerUnaryReactor* RetargeterService::GetCharacter(grpc::CallbackServerContext* context,
                                                          const v1::GetCharacterRequest* request,
                                                          v1::Character* response) {
  if (grpc::Status s = env_.auth->Check(context->client_metadata()); !s.ok()) {
    return Answer(context, s);
  }
  CharacterModelPtr model = env_.registry->Find(request->name());
  if (model == nullptr) {
    return Answer(context, {grpc::StatusCode::NOT_FOUND,
                            absl::StrCat("name: no character named \"", EchoName(request->name()),
                                         "\" (ListCharacters gives the ", env_.registry->size(),
                                         " loaded)")});
  }
  CharacterToProto(*model, request->include_skin(), response);
  return Answer(context, grpc::Status::OK);
}

grpc::ServerUnaryReactor* RetargeterService::GetStats(grpc::CallbackServerContext* context,
                                                      const v1::GetStatsRequest*,
                                                      v1::ServerStats* response) {
  if (grpc::Status s = env_.auth->Check(context->client_metadata()); !s.ok()) {
    return Answer(context, s);
  }
  const StatsSnapshot s = env_.stats->Snapshot();
  response->set_active_streams(static_cast<uint32_t>(s.active_streams));
  response->set_streams_total(s.streams_total);
  response->set_streams_rejected(s.streams_rejected);
  response->set_frames_received(s.frames_received);
  response->set_frames_processed(s.frames_processed);
  response->set_frames_dropped(s.frames_dropped);
  response->set_frames_per_second(s.frames_per_second);
  response->set_solve_p50_us(s.solve_p50_us);
  response->set_solve_p99_us(s.solve_p99_us);
  response->set_uptime_s(s.uptime_s);
  response->set_characters(static_cast<uint32_t>(env_.registry->size()));
  return Answer(context, grpc::Status::OK);
}

grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>* RetargeterService::Retarget(
    grpc::CallbackServerContext* context) {
  return new RetargetReactor(env_, context);
}

}  // namespace aura::server
