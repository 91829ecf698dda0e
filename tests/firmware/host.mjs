#!/usr/bin/env node
// An independent Firmata host (issue 26, item 3): firmata.js's protocol implementation
// (firmata-io 2.3.0) on a serial device, a pseudo-terminal here. It completes firmata.js's
// handshake (version, firmware, capability and analog-mapping queries), reads A0's analog
// reports, writes PWM on pin 9 and pin 2 high, reads both back with pin-state queries, and
// prints what the board answered as one JSON object on stdout:
//   {"firmware": {"name", "major", "minor"}, "pins": [{"modes": [MODE...], "analogChannel"}],
//    "analogPins": [...], "resolution": {"adc", "pwm"} (the largest value, as firmata.js keeps
//    it for the board), "a0": [five values], "pin9": {"mode", "state"}, "pin2": {"mode",
//    "state"}}
//   node host.mjs DEVICE [--wait-announcement]
import fs from 'node:fs';
import tty from 'node:tty';
import { EventEmitter } from 'node:events';
import bindTransport from 'firmata-io';

const Firmata = bindTransport.Firmata;
const device = process.argv[2];
// --wait-announcement: leave the handshake to firmata.js alone (it waits for the boot
// announcement, then queries), as tests/firmware/handshakes.sh measures.
const askAtOnce = !process.argv.includes('--wait-announcement');
if (!device) {
  process.stderr.write('usage: node host.mjs DEVICE [--wait-announcement]\n');
  process.exit(2);
}

// The device as firmata.js's transport: "data" events and write(buffer, callback).
class Device extends EventEmitter {
  constructor(path) {
    super();
    this.fd = fs.openSync(path, 'r+');
    // A terminal's own stream (libuv's tty handle, not a thread blocked in read), raw.
    this.stream = new tty.ReadStream(this.fd);
    this.stream.setRawMode(true);
    this.stream.on('data', (d) => this.emit('data', d));
    this.stream.on('error', (e) => this.emit('error', e));
    setImmediate(() => this.emit('open'));
    // Ask at once for what a Uno announces when it boots, its version and firmware (airmotor-rig's
    // board, which does not boot, announces nothing): else firmata.js waits its
    // reportVersionTimeout first (tests/firmware/handshakes.sh measures both, docs/hardware.md).
    if (askAtOnce) fs.writeSync(this.fd, Buffer.from([0xf9, 0xf0, 0x79, 0xf7]));
  }
  // In order, as a serial port writes: fs.write runs on libuv's thread pool, where two writes in
  // flight can reach the device in either order (a firmware query ahead of the version query,
  // whose answers firmata.js then drops: the handshake stalled about once in 30).
  write(buffer, callback) {
    let error = null;
    try {
      fs.writeSync(this.fd, Buffer.from(buffer));
    } catch (e) {
      error = e;
    }
    if (callback) setImmediate(() => callback(error));
  }
}

const fail = (why) => {
  process.stderr.write('host.mjs: ' + why + '\n');
  process.exit(1);
};
setTimeout(() => fail('no answer within 60 s'), 60000).unref();

// firmata.js's own wait for the announcement: 3 s as measured (its default is 5 s); with the
// queries sent at once it never runs out.
const board = new Firmata(new Device(device), { reportVersionTimeout: askAtOnce ? 10000 : 3000 });
board.on('error', (e) => fail(String(e)));
board.on('ready', () => {
  const out = {
    firmware: { name: board.firmware.name, major: board.firmware.version.major,
                minor: board.firmware.version.minor },
    pins: board.pins.map((p) => ({ modes: p.supportedModes, analogChannel: p.analogChannel })),
    analogPins: board.analogPins,
    resolution: { adc: board.RESOLUTION.ADC, pwm: board.RESOLUTION.PWM },
    a0: [],
  };
  board.setSamplingInterval(10);
  let written = false;  // the reports go on until the board has the request to stop them
  board.analogRead(0, (value) => {
    if (written) return;
    out.a0.push(value);
    if (out.a0.length < 5) return;
    written = true;
    board.reportAnalogPin(0, 0);
    board.pinMode(9, board.MODES.PWM);
    board.analogWrite(9, 100);
    board.pinMode(2, board.MODES.OUTPUT);
    board.digitalWrite(2, board.HIGH);
    setTimeout(() => board.queryPinState(9, () => {
      out.pin9 = { mode: board.pins[9].mode, state: board.pins[9].state };
      board.queryPinState(2, () => {
        out.pin2 = { mode: board.pins[2].mode, state: board.pins[2].state };
        board.analogWrite(9, 0);
        board.digitalWrite(2, board.LOW);
        setTimeout(() => {
          process.stdout.write(JSON.stringify(out) + '\n');
          process.exit(0);
        }, 100);
      });
    }), 100);
  });
});
