"""Devices: the haptic bridge, a device-agnostic pose-in / force-out UDP protocol at up to 1 kHz beside the
physics (:mod:`.protocol`, :mod:`.loop`, :mod:`.bridge`), and a simulated device that replays a hand
(:mod:`.simulated`); :mod:`.endpoint` runs the same force loop for a physics stepped elsewhere (the web trainer's
env). The wire format and a driver guide: docs/haptic-bridge.md."""

from .bridge import BridgeError, ForceServer, HapticBridge
from .endpoint import DeviceEndpoint, HandCommand
from .loop import BridgeConfig, ForceLoop, LoopCounters, Snapshot
from .mapping import DeviceMapping
from .protocol import ProtocolError
from .simulated import DeviceRecord, SimulatedDevice, scripted_motion, trajectory_motion

__all__ = [
    "BridgeConfig",
    "BridgeError",
    "DeviceEndpoint",
    "DeviceMapping",
    "DeviceRecord",
    "ForceLoop",
    "ForceServer",
    "HandCommand",
    "HapticBridge",
    "LoopCounters",
    "ProtocolError",
    "SimulatedDevice",
    "Snapshot",
    "scripted_motion",
    "trajectory_motion",
]
