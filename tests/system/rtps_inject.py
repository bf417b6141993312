#!/usr/bin/env python3
"""rtps_inject: a raw UDP injector of forged Actuators (secure_system.sh).

It plays an attacker on the network who saw the flight node's traffic: it knows the run_id,
the flight node's Actuators writer GUID and its next sequence number (from fake_sim's
--rogue-info FILE: "RUN_ID NEXT_TICK WRITER_GUID NEXT_SEQ") and sends hand-built RTPS DATA
submessages (RTPS 2.3, section 8.3.7.2) carrying a CDR Actuators payload (idl/vesvision.idl)
to every user-traffic unicast port a participant of the domain may listen on
(7400 + 250 domain + 11 + 2 participant_id, RTPS 9.6.1.1). Without DDS Security (or with
Actuators unprotected) the sim takes them as the flight node's answers.
"""
import argparse
import socket
import struct
import sys
import time


class Cdr:
    """Plain little-endian CDR (XCDR1), alignment counted from the payload start."""

    def __init__(self):
        self.data = bytearray()

    def align(self, n):
        self.data += b"\0" * (-len(self.data) % n)

    def put(self, fmt, value, size):
        self.align(size)
        self.data += struct.pack("<" + fmt, value)

    def string(self, text):
        raw = text.encode() + b"\0"
        self.put("I", len(raw), 4)
        self.data += raw


CMD_WRITE_MESSAGE = 9  # enum CommandKind, idl/vesvision.idl


def actuators_payload(run_id, tick, text):
    c = Cdr()
    c.put("Q", run_id, 8)
    c.put("Q", tick, 8)
    c.put("d", 0.0, 8)          # time_s
    c.put("B", 1, 1)            # gun_set
    c.put("d", 1e3, 8)          # gun_current_A
    c.put("d", 1e6, 8)          # gun_voltage_V
    c.put("I", 1, 4)            # commands: one
    c.put("I", CMD_WRITE_MESSAGE, 4)
    c.put("i", -1, 4)           # tether
    for _ in range(3):
        c.put("d", 0.0, 8)      # arg0..arg2
    c.string(text)
    c.put("B", 0, 1)            # has_state_hook
    c.put("I", 0, 4)            # flight_state: empty
    return b"\x00\x01\x00\x00" + bytes(c.data)  # encapsulation CDR_LE


def rtps_data(guid, seq, payload):
    prefix, writer_id = guid[:12], guid[12:]
    header = b"RTPS" + bytes([2, 3]) + bytes([0x01, 0x0F]) + prefix
    body = struct.pack("<HH", 0, 16)             # extraFlags, octetsToInlineQos
    body += b"\0\0\0\0" + writer_id              # readerId ENTITYID_UNKNOWN, writerId
    body += struct.pack("<iI", seq >> 32, seq & 0xFFFFFFFF)
    body += payload
    body += b"\0" * (-len(body) % 4)
    # DATA (0x15), flags E (little endian) | D (data present)
    return header + struct.pack("<BBH", 0x15, 0x01 | 0x04, len(body)) + body


def rtps_gap(guid, first, count):
    """A GAP submessage (RTPS 8.3.7.4) declaring [first, first + count) irrelevant."""
    prefix, writer_id = guid[:12], guid[12:]
    header = b"RTPS" + bytes([2, 3]) + bytes([0x01, 0x0F]) + prefix
    base = first + count
    body = b"\0\0\0\0" + writer_id
    body += struct.pack("<iI", first >> 32, first & 0xFFFFFFFF)
    body += struct.pack("<iII", base >> 32, base & 0xFFFFFFFF, 0)  # gapList: base, numBits 0
    return header + struct.pack("<BBH", 0x08, 0x01, len(body)) + body


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--info", required=True, help="fake_sim --rogue-info FILE")
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--for-ms", type=int, default=3000)
    ap.add_argument("--gap", action="store_true",
                    help="send GAP messages for the next sequence numbers instead of DATA")
    args = ap.parse_args()
    deadline = time.time() + 60
    while True:
        try:
            with open(args.info) as f:
                run_id, next_tick, guid_hex, next_seq = f.read().split()[:4]
            break
        except (OSError, ValueError):
            if time.time() > deadline:
                sys.exit(f"rtps_inject: no {args.info} within 60 s")
            time.sleep(0.02)
    run_id, next_tick, next_seq = int(run_id), int(next_tick), int(next_seq)
    guid = bytes.fromhex(guid_hex)
    ports = [7400 + 250 * args.domain + 11 + 2 * p for p in range(32)]
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sent = 0
    end = time.time() + args.for_ms / 1000
    while time.time() < end:
        if args.gap:
            messages = [rtps_gap(guid, next_seq, 20)]
        else:
            # Every sequence number the flight node may use next, each the answer the sim waits
            # for: the first one delivered is taken, the flight node's own is then a duplicate.
            messages = [rtps_data(guid, next_seq + k,
                                  actuators_payload(run_id, next_tick, "forged by rtps_inject"))
                        for k in range(20)]
        for message in messages:
            for port in ports:
                sock.sendto(message, ("127.0.0.1", port))
                sent += 1
        time.sleep(0.05)
    kind = "GAP" if args.gap else "DATA"
    print(f"rtps_inject: {sent} forged {kind} datagrams sent to ports {ports[0]}..{ports[-1]}")


if __name__ == "__main__":
    main()
