# fsdyn_storage: the SQLite store (store.h). Links SQLite and Threads only: no gRPC, no protobuf
# (DESIGN.md "Layers": storage never includes gRPC).
find_package(SQLite3 REQUIRED)
add_library(fsdyn_storage STATIC
  batch_ops.cc
  codec.cc
  migrations.cc
  paths.cc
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
target_link_libraries(fsdyn_storage PUBLIC SQLite::SQLite3 Threads::Threads)
