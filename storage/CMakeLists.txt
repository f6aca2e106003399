# fsdyn_storage: the SQLite and PostgreSQL stores (store.h). Links SQLite, libpq and Threads only: no gRPC, no
# protobuf (docs/design.md "Layers": storage never includes gRPC).
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(fsdyn_storage STATIC
  batch_ops.cc
  codec.cc
  migrations.cc
  paths.cc
  postgres_batch.cc
  postgres_conn.cc
  postgres_lease.cc
  postgres_migrations.cc
  postgres_notifier.cc
  postgres_results.cc
  postgres_rows.cc
  postgres_store.cc
  postgres_write_queue.cc
  reader_pool.cc
  run_rows.cc
  sqlite_store_batch.cc
  run_writer_impl.cc
  sqlite.cc
  sqlite_store.cc
  store.cc
  write_ops.cc
  write_queue.cc
)
target_include_directories(fsdyn_storage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fsdyn_storage PUBLIC fsdyn_base SQLite::SQLite3 PkgConfig::LIBPQ Threads::Threads)
