    // ---- shadow_test.glsl, spliced into shade_hit only for scenes with shadows = true: a
    // shadow ray from the hit, offset along the facing normal, traced to light li with the same
    // test and refiner; any hit before the light puts the point in shadow.
    {
      vec3 o = p + sc.march.shadow_bias * n;
      vec3 to = light.position - o;
      float reach = sqrt(dot3(to, to));
      Ray shadow = Ray(o, to * (1.0 / reach), vec3(0.0), 0.0);
      if (trace_ray(shadow, reach, tally).surface >= 0) continue;
    }
