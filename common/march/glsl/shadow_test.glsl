    // ---- shadow_test.glsl, spliced into shade_hit only for scenes with shadows = true: a
    // shadow ray from the hit, offset along the facing normal, traced to light li with the same
    // test and refiner; any hit before the light puts the point in shadow.
    {
      real3 o = p + sc.march.shadow_bias * n;
      real3 to = light.position - o;
      real reach = sqrt(dot3(to, to));
      Ray shadow = Ray(o, to * (1.0 / reach), real3(0.0), 0.0);
      if (trace_ray(shadow, reach, tally).surface >= 0) continue;
    }
