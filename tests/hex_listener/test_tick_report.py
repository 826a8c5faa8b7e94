"""sim/tick_report on the wire: exact round trip of every float, and any malformed report refused naming it."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from rclpy.serialization import deserialize_message, serialize_message

from diagnostic_msgs.msg import DiagnosticArray
from hex_common.contacts import LINK_KINDS, ContactSample, TickReport
from hex_common.messages import TICK_REPORT_STATUS, tick_report_from_msg, tick_report_msg, time_msg
from hex_common.robot_model import JOINT_NAMES

FLOATS = st.floats(allow_nan=False, allow_infinity=False, width=64)


@settings(max_examples=200, deadline=None)
@given(st.lists(FLOATS, min_size=len(LINK_KINDS), max_size=len(LINK_KINDS)), FLOATS, FLOATS,
       st.lists(FLOATS, min_size=len(JOINT_NAMES), max_size=len(JOINT_NAMES)),
       st.text(st.characters(blacklist_characters="\x00", blacklist_categories=("Cs",)), max_size=40),  # C strings
       st.integers(0, 2**40))
def test_a_report_comes_back_from_the_wire_to_the_bit(impulse, thorax, self_time, temps, shutdown, ns):
    report = TickReport(ContactSample(np.array(impulse), thorax, self_time), np.array(temps), shutdown)
    wire = serialize_message(tick_report_msg(report, time_msg(ns)))
    t_ns, back = tick_report_from_msg(deserialize_message(wire, DiagnosticArray))
    assert t_ns == ns and back.shutdown == shutdown
    assert back.contacts.impulse.tobytes() == np.array(impulse).tobytes()  # -0.0 and all: the same bits
    assert (back.contacts.thorax_time, back.contacts.self_contact_time) == (thorax, self_time)
    assert back.servo_temperatures.tobytes() == np.array(temps).tobytes()


def _report():
    return tick_report_msg(TickReport(ContactSample.zero(), np.full(len(JOINT_NAMES), 25.0)), time_msg(10**9))


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(["impulse", "thorax_time", "self_contact_time", "servo_temperatures"]),
       st.text(max_size=30))
def test_a_value_that_is_not_its_numbers_is_refused_naming_the_report(key, text):
    msg = _report()
    kv = next(v for v in msg.status[0].values if v.key == key)
    kv.value = text
    expected = {"impulse": len(LINK_KINDS), "servo_temperatures": len(JOINT_NAMES)}.get(key, 1)
    try:
        if key in ("impulse", "servo_temperatures"):
            valid = np.array(text.split(), dtype=float).shape == (expected,)
        else:
            valid = float(text) is not None
    except ValueError:
        valid = False
    if valid:
        tick_report_from_msg(msg)
    else:
        with pytest.raises(ValueError, match="malformed sim/tick_report message"):
            tick_report_from_msg(msg)


def test_a_report_without_its_status_or_a_value_is_refused():
    msg = _report()
    msg.status[0].name = "other"
    with pytest.raises(ValueError, match=f"no {TICK_REPORT_STATUS} status"):
        tick_report_from_msg(msg)
    msg = _report()
    msg.status[0].values = [v for v in msg.status[0].values if v.key != "thorax_time"]
    with pytest.raises(ValueError, match="malformed sim/tick_report message: 'thorax_time'"):
        tick_report_from_msg(msg)
