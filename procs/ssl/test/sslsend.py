"""Hand-encoded SSL datagrams for integ_ssl_udp.sh (protobuf wire format
written out, so the test does not share our encoder), sent by UDP; the
reply of a unicast port is printed as hex."""
import socket
import struct
import sys


def varint(v):
    out = b""
    while True:
        b = v & 0x7F
        v >>= 7
        out += bytes([b | (0x80 if v else 0)])
        if not v:
            return out


def field(num, wire, payload):
    return varint(num << 3 | wire) + payload


def vi(num, v):
    return field(num, 0, varint(v))


def f32(num, v):
    return field(num, 5, struct.pack("<f", v))


def msg(num, body):
    return field(num, 2, varint(len(body)) + body)


def robot_control():
    # RobotControl{robot_commands: [{id 3, move_command{local_velocity{0.5, -0.2, 1.0}}, kick_speed 2}]}
    local = f32(1, 0.5) + f32(2, -0.2) + f32(3, 1.0)
    cmd = vi(1, 3) + msg(2, msg(2, local)) + f32(3, 2.0)
    return msg(1, cmd)


def teleport():
    # SimulatorCommand{control{teleport_ball{x 1, y -2}, teleport_robot[{id{id 4, team YELLOW}, x 2, y 1, orientation 1.5}]}}
    ball = f32(1, 1.0) + f32(2, -2.0)
    robot = msg(1, vi(1, 4) + vi(2, 1)) + f32(2, 2.0) + f32(3, 1.0) + f32(4, 1.5)
    return msg(1, msg(1, ball) + msg(2, robot))


def referee():
    # Referee{packet_timestamp, stage NORMAL_FIRST_HALF, command FORCE_START, counter 7, command_timestamp, yellow, blue}
    team = msg(1, b"") + vi(2, 2) + vi(3, 0) + vi(5, 1) + vi(6, 4) + vi(7, 300000000) + vi(8, 0)
    team_y = field(1, 2, varint(4) + b"gelb") + vi(2, 2) + vi(3, 0) + vi(5, 1) + vi(6, 4) + vi(7, 300000000) + vi(8, 0)
    return (vi(1, 1765800000000000) + vi(2, 1) + vi(4, 3) + vi(5, 7) + vi(6, 1765800000000000)
            + msg(7, team_y) + msg(8, team))


GARBAGE = [b"", b"\xff" * 40, b"\x0a\xff\xff\xff\xff\x0f", bytes(range(256)), b"\x08" + b"\xff" * 11]


def send(addr, data, want_reply):
    host, port = addr.rsplit(":", 1)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
    s.settimeout(2.0)
    s.sendto(data, (host, int(port)))
    if want_reply:
        print(s.recv(65536).hex())
    s.close()


if __name__ == "__main__":
    kind, addr = sys.argv[1], sys.argv[2]
    reply = len(sys.argv) > 3 and sys.argv[3] == "reply"
    if kind == "garbage":
        for g in GARBAGE:
            send(addr, g, reply)
    else:
        send(addr, {"robot": robot_control, "teleport": teleport, "referee": referee}[kind](), reply)
