// A second independent Modbus peer (issue 26, item 4), written on Debian's libmodbus, the C
// library most Modbus tools use, beside pymodbus (modbus_peer_server.py).
//
//   libmodbus_peer server PORT                 Modbus TCP on 127.0.0.1 (PORT 0: a free port)
//   libmodbus_peer server --rtu DEVICE [BAUD]  Modbus RTU, unit 1, 8N1 (default 19200 baud)
//   libmodbus_peer client PORT [UNIT]          a Modbus TCP client of 127.0.0.1:PORT
//
// The server is modbus_peer_server.py's twin, so that the same tests run against both: it
// prints "port N" (TCP) or "rtu DEVICE" (RTU) once it serves, logs every write to stdout as
// "write hr ADDRESS V1 V2 ..." or "write co ADDRESS 0 1 ..." (flushed), holds input registers
// 0..3 = 2048, 5000, 0, 4096, holding registers 0..3 = 0, coils and discrete inputs 0..7 = 0,
// and answers exception 2 (illegal data address) beyond them (libmodbus's modbus_reply). TCP
// serves several connections at once; RTU ignores requests to other units, as a shared line does.
//
// The client reads commands from stdin, one per line, and prints one line per command:
//   read ir|hr ADDRESS COUNT    -> "ir ADDRESS V1 V2 ..." (unsigned 16-bit values)
//   read co ADDRESS COUNT       -> "co ADDRESS 0 1 ..."
//   write hr ADDRESS VALUE      -> "ok" (function 6, VALUE as 16-bit two's complement)
//   write hrs ADDRESS V1 V2 ... -> "ok" (function 16)
//   sleep MS                    -> "ok"
// and for a request the server refused or that failed, "error " and libmodbus's message
// ("Illegal data address", "Connection timed out", ...).
#include <errno.h>
#include <modbus.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: libmodbus_peer server PORT | server --rtu DEVICE [BAUD] | client PORT "
               "[UNIT]\n");
  return 2;
}

modbus_mapping_t* makeMapping() {
  modbus_mapping_t* m = modbus_mapping_new(8, 8, 4, 4);  // coils, inputs, holding, input regs
  if (!m) return nullptr;
  const uint16_t input[4] = {2048, 5000, 0, 4096};  // 0: mid-scale, 1: outside 0..4096
  std::memcpy(m->tab_input_registers, input, sizeof input);
  return m;
}

uint16_t word(const uint8_t* p) {
  return static_cast<uint16_t>((p[0] << 8) | p[1]);
}

// Answers one request (`length` bytes in `query`) and logs what it wrote.
void answer(modbus_t* ctx, const uint8_t* query, int length, modbus_mapping_t* map) {
  if (modbus_reply(ctx, query, length, map) == -1) return;
  const int at = modbus_get_header_length(ctx);
  const int function = query[at];
  const int address = word(query + at + 1);
  std::ostringstream line;
  switch (function) {
    case 0x05:  // write single coil
      if (address < map->nb_bits)
        line << "write co " << address << ' ' << int(map->tab_bits[address]);
      break;
    case 0x06:  // write single register
      if (address < map->nb_registers)
        line << "write hr " << address << ' ' << map->tab_registers[address];
      break;
    case 0x0F:    // write multiple coils
    case 0x10: {  // write multiple registers
      const int count = word(query + at + 3);
      const bool coils = function == 0x0F;
      if (address + count > (coils ? map->nb_bits : map->nb_registers)) break;
      line << "write " << (coils ? "co " : "hr ") << address;
      for (int i = 0; i < count; ++i)
        line << ' ' << (coils ? int(map->tab_bits[address + i]) : map->tab_registers[address + i]);
      break;
    }
    default:
      break;
  }
  if (!line.str().empty()) std::printf("%s\n", line.str().c_str());
  std::fflush(stdout);
}

int serveTcp(int port) {
  modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
  modbus_mapping_t* map = makeMapping();
  if (!ctx || !map) return 1;
  const int listener = modbus_tcp_listen(ctx, 8);
  if (listener == -1) {
    std::fprintf(stderr, "libmodbus_peer: cannot listen: %s\n", modbus_strerror(errno));
    return 1;
  }
  sockaddr_in bound{};
  socklen_t size = sizeof bound;
  getsockname(listener, reinterpret_cast<sockaddr*>(&bound), &size);
  std::printf("port %d\n", ntohs(bound.sin_port));
  std::fflush(stdout);
  fd_set open;
  FD_ZERO(&open);
  FD_SET(listener, &open);
  int highest = listener;
  std::vector<uint8_t> query(MODBUS_TCP_MAX_ADU_LENGTH);
  for (;;) {
    fd_set ready = open;
    if (select(highest + 1, &ready, nullptr, nullptr, nullptr) == -1) {
      if (errno == EINTR) continue;
      return 1;
    }
    for (int fd = 0; fd <= highest; ++fd) {
      if (!FD_ISSET(fd, &ready)) continue;
      if (fd == listener) {
        const int client = accept(listener, nullptr, nullptr);
        if (client == -1) continue;
        FD_SET(client, &open);
        if (client > highest) highest = client;
        continue;
      }
      modbus_set_socket(ctx, fd);
      const int length = modbus_receive(ctx, query.data());
      if (length > 0) {
        answer(ctx, query.data(), length, map);
      } else if (length == -1) {  // the client went away (or sent what is no Modbus)
        close(fd);
        FD_CLR(fd, &open);
      }
    }
  }
}

int serveRtu(const char* device, int baud) {
  modbus_t* ctx = modbus_new_rtu(device, baud, 'N', 8, 1);
  modbus_mapping_t* map = makeMapping();
  if (!ctx || !map || modbus_set_slave(ctx, 1) == -1 || modbus_connect(ctx) == -1) {
    std::fprintf(stderr, "libmodbus_peer: cannot open %s: %s\n", device, modbus_strerror(errno));
    return 1;
  }
  std::printf("rtu %s\n", device);
  std::fflush(stdout);
  std::vector<uint8_t> query(MODBUS_RTU_MAX_ADU_LENGTH);
  for (;;) {
    // 0: a request to another unit, ignored; -1: a damaged frame or a pause, read on.
    const int length = modbus_receive(ctx, query.data());
    if (length > 0) answer(ctx, query.data(), length, map);
  }
}

int client(int port, int unit) {
  modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
  if (!ctx || modbus_set_slave(ctx, unit) == -1 || modbus_connect(ctx) == -1) {
    std::printf("error %s\n", modbus_strerror(errno));
    return 1;
  }
  modbus_set_response_timeout(ctx, 2, 0);
  std::string text;
  while (std::getline(std::cin, text)) {
    std::istringstream in(text);
    std::string verb, table;
    in >> verb;
    if (verb.empty()) continue;
    std::ostringstream out;
    int rc = 0;
    if (verb == "sleep") {
      int ms = 0;
      in >> ms;
      std::this_thread::sleep_for(std::chrono::milliseconds(ms));
      out << "ok";
    } else if (verb == "read") {
      int address = 0, count = 1;
      in >> table >> address >> count;
      if (count < 1 || count > 125) count = 1;
      std::vector<uint16_t> regs(std::size_t(count), 0);
      std::vector<uint8_t> bits(std::size_t(count), 0);
      rc = table == "ir"   ? modbus_read_input_registers(ctx, address, count, regs.data())
           : table == "hr" ? modbus_read_registers(ctx, address, count, regs.data())
           : table == "co" ? modbus_read_bits(ctx, address, count, bits.data())
                           : (errno = EINVAL, -1);
      if (rc != -1) {
        out << table << ' ' << address;
        for (int i = 0; i < count; ++i)
          out << ' ' << (table == "co" ? int(bits[std::size_t(i)]) : regs[std::size_t(i)]);
      }
    } else if (verb == "write") {
      int address = 0;
      in >> table >> address;
      std::vector<uint16_t> values;
      for (long v; in >> v;)
        values.push_back(static_cast<uint16_t>(v));
      if (table == "hr" && values.size() == 1)
        rc = modbus_write_register(ctx, address, values.front());
      else if (table == "hrs" && !values.empty())
        rc = modbus_write_registers(ctx, address, int(values.size()), values.data());
      else
        rc = (errno = EINVAL, -1);
      if (rc != -1) out << "ok";
    } else {
      rc = (errno = EINVAL, -1);
    }
    if (rc == -1) out.str("error " + std::string(modbus_strerror(errno)));
    std::printf("%s\n", out.str().c_str());
    std::fflush(stdout);
  }
  modbus_close(ctx);
  modbus_free(ctx);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string mode = argv[1];
  if (mode == "server" && std::string(argv[2]) == "--rtu" && argc >= 4)
    return serveRtu(argv[3], argc > 4 ? std::atoi(argv[4]) : 19200);
  if (mode == "server") return serveTcp(std::atoi(argv[2]));
  if (mode == "client") return client(std::atoi(argv[2]), argc > 3 ? std::atoi(argv[3]) : 1);
  return usage();
}
