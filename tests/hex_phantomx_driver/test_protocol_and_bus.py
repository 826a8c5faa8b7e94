"""Protocol 1.0 bytes and the bus through dynamixel-sdk, against the emulated AX-12As."""
import math
import termios
import time

import pytest
from hypothesis import given, strategies as st

from hex_phantomx_driver.bus import BusError, PortLost, ServoBus
from hex_phantomx_driver.calibration import load_calibration
from hex_phantomx_driver.emulator import EmulatedBus
from hex_phantomx_driver.protocol import (CCW_ANGLE_LIMIT, CW_ANGLE_LIMIT, GOAL_POSITION, LOCK, MOVING_SPEED, TORQUE_ENABLE,
                                         checksum, describe_errors, error_bits, moving_speed, packet, speed_of,
                                         split_packets, sync_write)


def test_sync_write_of_two_goals_is_exactly_the_protocol_1_packet():
    # FF FF | FE (broadcast) | length 10 | 83 SYNC_WRITE | 1E goal address 30 | 02 bytes each
    # | id 1: 600 = 58 02 | id 2: 1023 = FF 03 | checksum ~(FE+0A+83+1E+02+01+58+02+02+FF+03) = F5
    expected = bytes.fromhex("ff ff fe 0a 83 1e 02 01 58 02 02 ff 03 f5")
    assert sync_write(30, {2: 1023, 1: 600}) == expected


def test_packets_round_trip_and_a_bad_checksum_is_detected():
    buffer = bytearray(b"\x00\x17" + packet(5, 0x02, bytes([36, 2])) + packet(6, 0x01))
    buffer[-1] ^= 0xFF
    (a, b) = split_packets(buffer)
    assert a == (5, 0x02, bytes([36, 2]), True) and b[:3] == (6, 0x01, b"") and b[3] is False
    assert checksum(bytes([1, 2, 1])) == 0xFB  # a ping of id 1: FF FF 01 02 01 FB


def wait_for(predicate, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while not predicate() and time.monotonic() < deadline:
        time.sleep(0.005)
    return predicate()


EMULATOR_LATENCY = 100  # [ms] the emulator answers from a thread of the test process: on a machine whose cores
#   are busy it may answer later than a real bus's 34 ms packet timeout (2 x the adapter's 16 ms latency timer)


@pytest.fixture
def bus():
    with EmulatedBus(range(1, 19)) as emulated:
        names = load_calibration().ids
        b = ServoBus(emulated.port, names=names, latency_ms=EMULATOR_LATENCY)
        yield emulated, b
        b.close()


def test_the_driver_writes_all_goals_in_one_sync_write_and_the_servos_follow(bus):
    emulated, b = bus
    b.ping_all(range(1, 19))
    b.set_torque(range(1, 19), True)
    b.write_goals({i: 512 + 10 * i for i in range(1, 19)})
    expected = sync_write(30, {i: 512 + 10 * i for i in range(1, 19)})
    assert wait_for(lambda: expected in emulated.received, 2.0)
    assert all(s.writes == 1 for s in emulated.servos.values())  # one packet, every servo
    time.sleep(0.2)
    assert [b.read_state(i)[0] for i in (1, 18)] == [522, 692]


def test_a_goal_out_of_range_is_never_partly_written(bus):
    emulated, b = bus
    sent = len(emulated.received)
    with pytest.raises(ValueError, match="out of 0..1023"):
        b.write_goals({1: 600, 2: 1024})
    time.sleep(0.05)
    assert len(emulated.received) == sent and emulated.servos[1].writes == 0


def test_a_servo_that_does_not_answer_is_named(bus):
    emulated, b = bus
    emulated.servos[7].silent = True
    with pytest.raises(BusError, match=r"servo id 7 \(j_c1_rr\) did not answer a ping"):
        b.ping_all(range(1, 19))
    with pytest.raises(BusError, match=r"servo id 7 \(j_c1_rr\) did not answer"):
        b.read_state(7)


def test_a_servo_error_bit_is_reported_not_ignored(bus):
    emulated, b = bus
    emulated.servos[9].error = 0x20 | 0x04
    assert b.read_state(9)[4] == 0x24
    with pytest.raises(BusError, match=r"servo id 9 \(j_thigh_rr\) reports overheating, overload"):
        b.set_torque([9], True)


def test_a_missing_port_is_a_clear_error():
    with pytest.raises(BusError, match="cannot open serial port /dev/does-not-exist"):
        ServoBus("/dev/does-not-exist")


def test_ticks_and_radians_at_both_ends_of_the_range():
    cal = load_calibration()
    assert cal.to_ticks("j_c1_lf", 0.0) == 512
    assert cal.to_ticks("j_c1_lf", math.radians(150)) == 1023 and cal.to_ticks("j_c1_lf", -math.radians(150)) == 0
    assert cal.to_angle("j_c1_lf", 1023) == pytest.approx(math.radians(150))
    assert cal.to_ticks("j_c1_rf", math.radians(150)) == 0  # mirrored servo: direction -1
    for name in ("j_thigh_lm", "j_tibia_rr"):
        for ticks in (0, 300, 1023):
            assert cal.to_ticks(name, cal.to_angle(name, ticks)) == ticks


def test_torque_off_reaches_every_servo_though_one_overheats_and_names_one_that_cannot_confirm(bus):
    emulated, b = bus
    for servo in emulated.servos.values():
        servo.table[TORQUE_ENABLE] = 1
    emulated.servos[4].error = 0x04  # overheating: every status packet carries it
    b.torque_off(range(1, 19))  # not refused for the alarm: torque off is what an alarm asks for
    assert all(s.table[TORQUE_ENABLE] == 0 for s in emulated.servos.values())
    for servo in emulated.servos.values():
        servo.table[TORQUE_ENABLE] = 1
    emulated.servos[7].silent = True
    with pytest.raises(BusError, match=r"servo id 7 \(j_c1_rr\) did not confirm torque off: cut the servo power"):
        b.torque_off(range(1, 19))
    assert all(s.table[TORQUE_ENABLE] == 0 for s in emulated.servos.values())  # the broadcast reached it too


@given(st.floats(min_value=0.011, max_value=6.18))
def test_moving_speed_is_the_slowest_setting_that_keeps_up_with_the_speed_asked_for(speed):
    units = moving_speed(speed)
    assert 1 <= units <= 1023 and speed_of(units) >= speed
    assert units == 1 or speed_of(units - 1) < speed
    assert moving_speed(4.0) == 345  # 4 rad/s = 38.2 rpm, at ~0.111 rpm per unit


def test_the_servos_own_angle_limits_refuse_a_goal_outside_them_and_say_so(bus):
    emulated, b = bus
    servo = emulated.servos[3]
    assert b.configure(3, 200, 800, moving_speed(1.0)) is True  # the factory's 0..1023 differ: written
    assert (servo.get(CW_ANGLE_LIMIT), servo.get(CCW_ANGLE_LIMIT), servo.get(MOVING_SPEED)) == (200, 800, 87)
    assert b.configure(3, 200, 800, moving_speed(1.0)) is False and servo.eeprom_writes == 1  # the same: not again
    b.set_torque([3], True)
    b.write_goals({3: 600})
    assert wait_for(lambda: servo.get(GOAL_POSITION) == 600, 2.0)
    b.write_goals({3: 900})  # past CCW: whatever sent it, the servo keeps its goal and reports the error
    assert wait_for(lambda: servo.writes == 2, 2.0)
    error = b.read_state(3)[4]  # answered after the write was taken (one thread serves the bus in order)
    assert servo.get(GOAL_POSITION) == 600 and "angle limit" in describe_errors(error)
    with pytest.raises(ValueError, match="0 <= cw < ccw"):
        b.configure(3, 0, 0, 1)  # both 0 is wheel mode: refused before anything is written


def test_a_servo_whose_alarm_shutdown_was_turned_off_gets_the_one_the_sim_assumes(bus):
    """The simulated AX-12A cuts torque on overheating (70 C) and overload, as the factory setting does: a servo
    set otherwise by another tool is set back, or a gait could overheat on the robot as it never did in the sim."""
    emulated, b = bus
    servo = emulated.servos[9]
    servo.table[11], servo.table[18] = 85, 0x00  # Temperature Limit, Alarm Shutdown: nothing cuts torque
    assert b.configure(9, 200, 800, 345) is True  # the defaults: the factory's, which the sim assumes
    assert (servo.table[11], servo.table[18]) == (70, 0x24) and servo.eeprom_writes == 3
    assert error_bits(["overload", "overheating"]) == 0x24
    assert b.configure(9, 200, 800, 345, temperature_limit=65, shutdown=0x20) is True
    assert (servo.table[11], servo.table[18]) == (65, 0x20) and servo.eeprom_writes == 5  # only those two again
    assert b.configure(9, 200, 800, 345, temperature_limit=65, shutdown=0x20) is False and servo.eeprom_writes == 5


def test_a_servo_that_does_not_keep_its_angle_limits_is_named(bus):
    emulated, b = bus
    emulated.servos[5].table[LOCK] = 1  # EEPROM locked until a power cycle
    with pytest.raises(BusError, match=r"servo id 5 \(j_tibia_rf\) did not keep its angle limits \(is its EEPROM locked"):
        b.configure(5, 100, 900, 345)


@pytest.mark.parametrize("failure", [OSError(5, "Input/output error"), termios.error(5, "Input/output error")])
def test_a_port_that_fails_mid_call_is_a_port_lost_naming_it_and_frees_the_port(bus, failure):
    """An unplugged adapter fails in pyserial's read (an OSError) or in its flush of the tty (termios.error,
    which is not one): either is the port lost, not a crash of the driver; the next call may use the port."""
    emulated, b = bus

    def unplugged():
        raise failure
    b.port.ser.reset_input_buffer = unplugged
    with pytest.raises(PortLost, match=f"serial port {emulated.port} failed"):
        b.read_state(1)
    assert b.port.is_using is False


def test_a_ctrl_c_in_the_middle_of_a_packet_leaves_the_bus_usable_for_the_shutdown(bus):
    """SIGINT lands while a status packet is awaited: the SDK has marked the port busy and never clears it,
    so the shutdown's walk to the stance and its torque off would both be refused as 'port in use'."""
    emulated, b = bus
    b.set_torque(range(1, 19), True)
    receive = b.packets.rxPacket

    def interrupted(port):
        b.packets.rxPacket = receive  # once
        raise KeyboardInterrupt
    b.packets.rxPacket = interrupted
    with pytest.raises(KeyboardInterrupt):
        b.read_state(1)
    b.write_goals({i: 500 for i in range(1, 19)})  # what the driver's shutdown does next (its walk to the stance)
    assert wait_for(lambda: all(s.get(30) == 500 for s in emulated.servos.values()), 2.0)
