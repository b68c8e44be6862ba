# airframe: placeholder until the module lands (see issue 2 item 3).
