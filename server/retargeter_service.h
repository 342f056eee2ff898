// The aura.v1.Retargeter service on gRPC's callback API. Unary calls answer inline (they
// only copy immutable data); Retarget makes one RetargetReactor per stream. The server that
// hosts it is server_lifecycle.h.
#pragma once

#include <grpcpp/grpcpp.h>

#include "aura/v1/retarget_service.grpc.pb.h"
#include "server/retarget_reactor.h"

namespace aura::server {

class RetargeterService final : public aura::v1::Retargeter::CallbackService {
 public:
  explicit RetargeterService(StreamEnv env) : env_(std::move(env)) {}

  grpc::ServerUnaryReactor* ListCharacters(grpc::CallbackServerContext* context,
                                           const aura::v1::ListCharactersRequest* request,
                                           aura::v1::ListCharactersResponse* response) override;
  grpc::ServerUnaryReactor* GetCharacter(grpc::CallbackServerContext* context,
                                         const aura::v1::GetCharacterRequest* request,
                                         aura::v1::Character* response) override;
  grpc::ServerUnaryReactor* GetStats(grpc::CallbackServerContext* context,
                                     const aura::v1::GetStatsRequest* request,
                                     aura::v1::ServerStats* response) override;
  grpc::ServerBidiReactor<aura::v1::RetargetRequest, aura::v1::RetargetResponse>* Retarget(
      grpc::CallbackServerContext* context) override;

 private:
  StreamEnv env_;
};

}  // namespace aura::server
