# CAN configuration of a differential-drive base that reports free-running 16-bit wheel encoder counters
# (wrapping at 65535) and a yaw-rate-only gyro. Same schema as example.yaml (see its header).

socket:
  interface: can0
  receive_fd_frames: false
  receive_error_frames: true
  filter_mapped_ids: true

odometry:
  kinematics: differential_drive
  track_width_m: 0.42
  max_tick_interval_s: 0.2
  ticks:
    counter_bits: 16
    ticks_per_m: 1303.8        # 1024-count encoder on a 0.25 m wheel, direct drive: 1024 / (pi * 0.25)
  integrator:
    imu_yaw_rate_weight: 0.9
    imu_timeout_s: 0.05

messages:
  # Motor controller, 50 Hz: left and right counters as u16 big-endian (Motorola) in bytes 0-1 and 2-3.
  - name: wheel_ticks
    id: 0x200
    length: 4
    timeout_s: 0.1
    signals:
      - {name: left_ticks, start_bit: 7, length: 16, byte_order: big_endian, unit: ticks,
         target: wheel.left_ticks}
      - {name: right_ticks, start_bit: 23, length: 16, byte_order: big_endian, unit: ticks,
         target: wheel.right_ticks}

  # Single-axis gyro, 100 Hz: yaw rate as a signed little-endian 16-bit value, 0.001 rad/s per bit.
  - name: gyro
    id: 0x310
    length: 2
    timeout_s: 0.05
    signals:
      - {name: yaw_rate, start_bit: 0, length: 16, signed: true, factor: 0.001, unit: rad/s,
         target: imu.angular_velocity.z}
