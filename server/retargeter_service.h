// The aura.v1.Retargeter service on gRPC's callback API. Unary calls answer inline (they
// only copy immutable data); Retarget, registered raw (its reactor parses the requests, see
// retarget_reactor.h), makes one RetargetReactor per stream. The server that
// hosts it is server_lifecycle.h.
#pragma once

#include <grpcpp/grpcpp.h>

#include "aura/v1/retarget_service.grpc.pb.h"
#include "server/retarget_reactor.h"

namespace aura::server {

// Retargeter::CallbackService with Retarget raw.
using RetargeterCallbackBase = aura::v1::Retargeter::WithCallbackMethod_ListCharacters<
    aura::v1::Retargeter::WithCallbackMethod_GetCharacter<
        aura::v1::Retargeter::WithRawCallbackMethod_Retarget<
            aura::v1::Retargeter::WithCallbackMethod_GetStats<aura::v1::Retargeter::Service>>>>;

class RetargeterService final : public RetargeterCallbackBase {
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
  grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>* Retarget(
      grpc::CallbackServerContext* context) override;

 private:
  StreamEnv env_;
};

}  // namespace aura::server
