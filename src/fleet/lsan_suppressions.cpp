// Debian's libpqxx 6.4.5 leaks the error result of a query sent on a connection the server has
// closed (the PGresult is not cleared when its error handling throws; fixed upstream in 7.x,
// jtv/libpqxx#500). The restart tests do exactly that, and so does a worker whose server
// restarts; only allocations made inside libpqxx are exempt, never the queue's own. Linked into
// the programs that meet it (penscript_fleet_lsan) in the sanitizer build.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libpqxx-6.4.so\n";
}
