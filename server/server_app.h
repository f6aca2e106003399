// ServerApp is a whole fsdynd: store, worker pool, RunService, the gRPC server (with health checking and
// reflection) and the HTTP/JSON gateway, started and stopped together. main() builds one from flags; tests
// can build one in-process.
#pragma once

#include <memory>
#include <string>

#include "server/executor.h"
#include "server/slurm_executor.h"
#include "server/http_gateway.h"
#include "server/run_service.h"
#include "storage/store.h"

namespace grpc {
class Server;
class Service;
}

namespace fsdyn::server {

class DatabaseLock;

struct ServerConfig {
  std::string db_path;          // empty = storage::default_database_path()
  std::string store_url;        // when set, the store instead of db_path: postgresql://... (storage::Store::open_url)
  std::string host = "127.0.0.1";
  int grpc_port = 7450;         // 0 = any free port
  int http_port = 7451;         // 0 = any free port; -1 = no HTTP gateway
  int workers = 0;              // 0 = hardware threads
  std::string token;            // single admin bearer token; empty = none
  std::string token_file;       // "token user role" lines (server/token_file.h); empty = none
  std::string tls_cert, tls_key;  // PEM files: TLS on both ports when set
  std::string tls_client_ca;    // PEM file: client certificates signed by it are required (mTLS)
  std::string cert_users;       // "common-name user role" lines (server/cert_users.h): mTLS certificates as users
  int64_t db_max_bytes = 0;     // size cap of the database file (0 = the disk's size)
  std::string artifact_dir;     // field files of runs; empty = next to the database
  ServerLimits limits;
  std::chrono::milliseconds default_wall_time{std::chrono::hours(1)};
  size_t max_message_bytes = 64 << 20;  // request size limit: gRPC messages and HTTP bodies
  std::string executor = "local";  // "local": worker threads here; "slurm": batch jobs (docs/operations.md "Cluster")
  SlurmOptions slurm;              // --executor slurm only; db_path is filled in from db_path
};

class ServerApp {
 public:
  explicit ServerApp(ServerConfig config);
  ~ServerApp();

  // Loads the tokens, opens the store, requeues interrupted runs, starts workers and both transports. On
  // failure returns why (FailedPrecondition: bad flags or files, every token-file problem one a line, the
  // database owned by another server, a port in use; or the store's own Status). Warnings (e.g. a token file
  // others may read) are logged.
  Status start();
  int grpc_port() const { return grpc_port_; }
  int http_port() const { return http_port_; }

  // Graceful drain (SIGTERM): health NOT_SERVING, refuse new runs, end streams, stop and requeue running
  // runs, then stop the transports and close the store.
  void shutdown();

 private:
  ServerConfig config_;
  std::unique_ptr<DatabaseLock> db_lock_;  // held from before the store opens until after it closes
  std::unique_ptr<storage::Store> store_;
  std::unique_ptr<Executor> executor_;
  std::unique_ptr<RunService> service_;
  std::unique_ptr<grpc::Server> grpc_server_;
  std::unique_ptr<HttpGateway> http_;
  std::vector<std::unique_ptr<grpc::Service>> grpc_services_;
  int grpc_port_ = -1;
  int http_port_ = -1;
  bool stopped_ = false;
};

}  // namespace fsdyn::server
