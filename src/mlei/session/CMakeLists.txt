# session layer: a crash-safe BO session over JSON lines (`mlei session`); sources are added to mlei_session.
target_sources(mlei_session PRIVATE session.cpp request.cpp folder_lock.cpp channel.cpp)
