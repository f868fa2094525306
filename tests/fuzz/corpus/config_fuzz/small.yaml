hose:
  length_m: 25
  modes: {lateral: 8}
flight: {sideslip_deg: 2}
node:
  receiver_ids: [2, 3]
