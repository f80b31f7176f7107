/*
 * web/report.js — the fairway report page (docs/report.md). A classic script
 * (no ES modules: the page runs from file://). It renders the sections from the
 * results embedded by `fairway report` (<script id="fw-results">, the same data
 * as results.json), places the inline SVG charts, and runs the what-if panel
 * with the WebAssembly module (FairwayModule + fairwayApi, inline above).
 */
(function () {
    'use strict';

    var R = JSON.parse(document.getElementById('fw-results').textContent);
    var KNOT = 1852 / 3600;

    /* ------------------------------------------------------------ helpers */

    function el(tag, attrs, kids) {
        var e = document.createElement(tag);
        if (attrs) for (var k in attrs) {
            if (attrs[k] === undefined || attrs[k] === null) continue;
            if (k === 'text') e.textContent = attrs[k];
            else if (k === 'cls') e.className = attrs[k];
            else e.setAttribute(k, attrs[k]);
        }
        if (kids) for (var i = 0; i < kids.length; i++) {
            var c = kids[i];
            if (c === null || c === undefined) continue;
            e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
        }
        return e;
    }
    function finite(v) { return typeof v === 'number' && isFinite(v); }
    /* Never NaN on screen: a dash for what is not a finite number. */
    function fmt(v, d) {
        if (!finite(v)) return '\u2013';
        return v.toFixed(d === undefined ? 2 : d);
    }
    function fmtSig(v, s) {
        if (!finite(v)) return '\u2013';
        if (v === 0) return '0';
        var a = Math.abs(v);
        if (a >= 1e-3 && a < 1e6) return Number(v.toPrecision(s || 3)).toString();
        return v.toExponential((s || 3) - 1);
    }
    function fmtP(v, short) {
        if (!finite(v)) return '\u2013';
        if (v === 0) return short ? '< 1e-300' : '< 1e-300 (0 in double precision)';
        /* below 1e-12 the value only says "negligible": the model is not that accurate */
        if (v < 1e-12) return short ? '< 1e-12' : '< 1e-12 (negligible; ' + v.toExponential(1) + ')';
        return v.toExponential(2);
    }
    function usd(v) {
        if (!finite(v)) return '\u2013';
        if (Math.abs(v) >= 1e6) return '$' + (v / 1e6).toFixed(2) + ' M';
        if (Math.abs(v) >= 1e3) return '$' + (v / 1e3).toFixed(1) + ' k';
        return '$' + v.toFixed(0);
    }
    function yesno(b) { return el('span', {cls: b ? 'yes' : 'no', text: b ? 'yes' : 'no'}); }
    function unit(u) { return el('span', {cls: 'unit', text: u ? ' [' + u + ']' : ''}); }
    function th(text, u, cls) { return el('th', {cls: cls}, [text, u ? unit(u) : null]); }
    function td(v, cls) { return el('td', {cls: cls}, [v]); }
    function num(v, d) { return td(fmt(v, d), 'num'); }
    function kvTable(rows, id) {
        var t = el('table', {cls: 'kv', id: id});
        rows.forEach(function (r) {
            if (!r) return;
            t.appendChild(el('tr', null, [th(r[0], r[1]), el('td', {cls: 'num'}, [r[2]])]));
        });
        return t;
    }
    function grid(headers, rows, cls) {
        var t = el('table', {cls: cls});
        t.appendChild(el('tr', null, headers.map(function (h) { return Array.isArray(h) ? th(h[0], h[1], 'num') : th(h); })));
        rows.forEach(function (r) { t.appendChild(el('tr', null, r)); });
        return t;
    }
    function content(id) { return document.querySelector('#' + id + ' .content'); }
    function eqLink(id, text) { return el('a', {href: '#' + id, text: text}); }
    function note(text) { return el('p', {cls: 'note', text: text}); }

    /* ------------------------------------------------------------ methods registry */

    var METHODS = [
        ['eq-5-38', 'Eq. 5.38', 'Modified Pierson\u2013Moskowitz spectrum',
            'S(\u03c9) of the sea from Hs and Tz; the design sea state, the policy grid and the what-if panel use it (docs/method.md).'],
        ['eq-5-4', 'Eq. 5.4\u20135.7', 'Transfer function, response spectrum and moments',
            'The vertical motion of the critical point z = heave \u2212 (x \u2212 x_ref) pitch; S_r = |H_z|\u00b2 S; moments m0, m2, m4 in encounter frequency (Eq. 5.6), waves in finite depth (dispersion, Eq. 5.7).'],
        ['rao-closed', 'Jensen et al. (2004)', 'Closed-form heave and pitch',
            'Closed-form transfer functions for a box-like hull; indicative only in shallow water (h/T < 3) and near encounter resonance (docs/motion_validation.md).'],
        ['eq-5-39', 'Eq. 5.39', 'Squat (Barrass)',
            'Maximum sinkage from the blockage of the cross-section and the speed; valid over the ranges in docs/squat.md.'],
        ['eq-5-1', 'Eq. 5.1', 'Available underkeel clearance',
            'kc = h \u2212 T \u2212 squat, h the water depth (bed below chart datum plus the water level).'],
        ['eq-5-24', 'Eq. 5.24\u20135.25', 'Probability of touching the bottom (first passage)',
            'Poisson rate of down-crossings of \u2212kc by a Gaussian motion (Rice), over the duration of the transit.'],
        ['eq-5-28', 'Eq. 5.28', 'Minimum safe clearance \u03b2',
            'The clearance whose touch probability is the acceptable \u03b1 (with the erratum noted in docs/method.md).'],
        ['eq-5-29', 'Eq. 5.29\u20135.37', 'Extreme motion and penetration',
            'Ochi\u2019s extreme of the motion with exceedance \u03b1 and the penetration \u0394 = \u03b7\u0304 \u2212 \u03b2.'],
        ['eq-6-4', 'Eq. 6.4\u20136.6', 'Sub-passages',
            'P(transit) = 1 \u2212 \u220f(1 \u2212 P_i); each segment gets an equal share of \u03b1; allowed when kc \u2265 \u03b2 in every segment.'],
        ['policy', 'Ch. 5.4.1, Table 5.2, Fig. 5.14\u20135.16', 'Entrance policy',
            'Allowed or not over Hs \u00d7 Tz, \u03b2/Hs, the required depth/draft and the largest draft (docs/policy.md).'],
        ['eq-2-1', 'Eq. 2.1\u20132.3', 'Channel width by the guidelines',
            'PIANC 1997 (Eq. 2.1, Tables A.1\u2013A.3), USACE and Thoresen ranges, the Vietnamese standard (Eq. 2.2\u20132.3) (docs/guidelines.md).'],
        ['eq-2-4', 'Eq. 2.4\u20132.5', 'Channel depth by the guidelines',
            'PIANC 1997 (Eq. 2.4 and the lumped ratios 1.1/1.3/1.5), USACE (draft + 1.2 Hs + squat + other), Thoresen, Vietnam (Eq. 2.5, Tables A.4\u2013A.6).'],
        ['eq-2-6', 'Eq. 2.6', 'Safety criterion (Poisson)',
            'The lifetime probability of an accident and the acceptable probability per transit \u03b1.'],
        ['ch-6', 'Ch. 6, Eq. 6.1\u20136.3, Fig. 6.6', 'Lifetime simulation',
            'Departures, tide (Table 6.1) and wave climate (Tables 6.2\u20136.3); a ship sails when the transit is allowed, else waits or tops up (docs/simulation.md).'],
        ['eq-2-7', 'Eq. 2.7\u20132.8', 'Costs and the optimum',
            'Waiting, top-up and dredging costs over the project life (discounted); the least-cost bed level for each speed and traffic.']
    ];
    function warningLink(w) {
        if (/closed-form|shallow water|resonance/i.test(w)) return 'rao-closed';
        if (/squat/i.test(w)) return 'eq-5-39';
        if (/energy lies outside/i.test(w)) return 'eq-5-4';
        if (/waves:|tables sum|tide/i.test(w)) return 'ch-6';
        if (/Pierson/i.test(w)) return 'eq-5-38';
        return null;
    }

    /* ------------------------------------------------------------ 1. project */

    var tc = R.transit_case || {}, ship = tc.ship || {}, segs = (tc.channel && tc.channel.segments) || [];
    var ukc = R.ukc || {};

    function renderProject() {
        var c = content('project');
        var pj = R.project || {};
        if (pj.note) c.appendChild(el('p', {cls: 'lead', text: pj.note}));
        c.appendChild(el('h3', {text: 'Channel' + (tc.channel && tc.channel.name ? ': ' + tc.channel.name : '')}));
        c.appendChild(grid(['segment', ['length', 'm'], ['bed below chart datum', 'm'], ['bottom width', 'm'], ['side slope', '1:n'], ['water depth at the design level', 'm']],
            segs.map(function (s, i) {
                return [td(s.name || 'segment ' + i), num(s.length_m, 0), num(s.depth_below_datum_m, 2), num(s.bottom_width_m, 0), num(s.side_slope, 1), num(s.depth_below_datum_m + tc.water_level_m, 2)];
            })));
        var g = el('div', {cls: 'grid2'});
        var left = el('div'), right = el('div');
        left.appendChild(el('h3', {text: 'Ship' + (ship.name ? ': ' + ship.name : '')}));
        left.appendChild(kvTable([
            ['Length between perpendiculars Lpp', 'm', fmt(ship.lpp_m, 1)],
            ['Beam B', 'm', fmt(ship.beam_m, 1)],
            ['Draft T', 'm', fmt(ship.draft_m, 2)],
            ['Block coefficient Cb', '', fmt(ship.block_coefficient, 4)],
            ['Critical point (from midships, + forward)', 'm', fmt(ukc.critical_point_x_m, 1) + (finite(ship.critical_point_x_m) ? '' : ' (the stern)')]
        ]));
        left.appendChild(el('h3', {text: 'Design condition of one transit'}));
        var sea = tc.sea || {};
        left.appendChild(kvTable([
            ['Wave spectrum', '', sea.spectrum || 'pm-modified'],
            ['Significant wave height Hs', 'm', fmt(sea.hs_m, 2)],
            ['Zero-crossing period Tz', 's', fmt(sea.tz_s, 2)],
            ['Wave heading relative to the ship', '\u00b0', fmt(ukc.heading_deg, 0) + ' (0 following, 180 head)'],
            ['Speed through the water', 'kn', fmt(ukc.speed_kn, 1)],
            ['Water level above chart datum', 'm', fmt(tc.water_level_m, 2)],
            ['Transfer functions (RAO source)', '', ukc.rao_source || (tc.rao && tc.rao.source) || ''],
            ['Acceptable P(touch) per transit \u03b1', '', fmtSig(ukc.alpha, 3)]
        ]));
        var tide = R.simulation_tide, waves = R.simulation_waves, sc = R.simulation_case;
        if (tide) {
            right.appendChild(el('h3', {text: 'Tide (lifetime simulation)'}));
            var rows = [['Mean level z0', 'm above CD', fmt(tide.z0_m, 3)]];
            (tide.constituents || []).forEach(function (k) {
                rows.push([k.name + ' amplitude, speed', 'm, \u00b0/h', fmt(k.amplitude_m, 3) + ', ' + fmt(k.speed_deg_h, 4)]);
            });
            if (tide.residual) rows.push(['Residual mean, s.d.', 'm', fmt(tide.residual.mean_m, 4) + ', ' + fmt(tide.residual.sd_m, 4)]);
            right.appendChild(kvTable(rows));
            if (tide.source) right.appendChild(note(tide.source));
        }
        if (waves) {
            right.appendChild(el('h3', {text: 'Wave climate (lifetime simulation)'}));
            var he = waves.hs_edges_m || [], te = waves.tz_edges_s || [];
            var p = 0, best = null;
            (waves.hs_tz_percent || []).forEach(function (row, i) {
                row.forEach(function (v, j) { p += v; if (!best || v > best.v) best = {v: v, i: i, j: j}; });
            });
            right.appendChild(kvTable([
                ['Hs classes', 'm', he.length ? fmt(he[0], 1) + '\u2013' + fmt(he[he.length - 1], 1) + ' (' + (he.length - 1) + ')' : '\u2013'],
                ['Tz classes', 's', te.length ? fmt(te[0], 1) + '\u2013' + fmt(te[te.length - 1], 1) + ' (' + (te.length - 1) + ')' : '\u2013'],
                ['Most frequent class', '%', best ? 'Hs ' + fmt(he[best.i], 1) + '\u2013' + fmt(he[best.i + 1], 1) + ' m, Tz ' +
                    fmt(te[best.j], 0) + '\u2013' + fmt(te[best.j + 1], 0) + ' s: ' + fmt(best.v, 2) : '\u2013'],
                ['Directions', '', (waves.directions || []).map(function (d) { return d.name; }).join(', ') || '\u2013']
            ]));
            if (waves.source) right.appendChild(note(waves.source));
        }
        if (sc && sc.costs) {
            right.appendChild(el('h3', {text: 'Criteria and costs (lifetime simulation)'}));
            var k = sc.costs;
            right.appendChild(kvTable([
                ['Acceptable P(touch) per transit \u03b1', '', fmtSig(sc.criterion && sc.criterion.alpha, 3)],
                ['Waiting', 'USD/h', fmt(k.waiting_usd_per_h, 0)],
                ['Top-up (lighter load)', 'USD/t', fmt(k.topup_usd_per_t, 0)],
                ['Dredging', 'USD/m\u00b3', fmt(k.dredging_usd_per_m3, 2)],
                ['Discount rate', 'per year', fmt(k.discount_rate, 3)],
                ['Project life', 'years', fmt(k.life_years, 0)]
            ]));
        }
        g.appendChild(left);
        g.appendChild(right);
        c.appendChild(g);
        if (tc.note) c.appendChild(note('Transit case: ' + tc.note));
    }

    /* ------------------------------------------------------------ 2. guidelines */

    var METHOD_NAMES = {pianc1997: 'PIANC 1997', usace: 'USACE', thoresen: 'Thoresen', vietnam: 'Vietnam'};
    function renderGuidelines() {
        var c = content('guidelines'), G = R.guideline;
        if (!G) { c.appendChild(note('The project has no guideline case.')); return; }
        var gc = R.guideline_case || {};
        if (gc.description) c.appendChild(el('p', {cls: 'lead', text: gc.description}));
        var box = el('div', {cls: 'grid2'});
        if (G.width) {
            var w = el('div');
            w.appendChild(el('h3', {text: 'Width of a ' + (G.width.lanes === 2 ? 'two' : 'one') + '-way channel (' + eqNo('eq-2-1') + ')'}));
            var rows = [];
            Object.keys(METHOD_NAMES).forEach(function (m) {
                var x = G.width[m];
                if (!x) return;
                var range = x.range ? fmt(x.range.min_m, 1) + '\u2013' + fmt(x.range.max_m, 1) : '';
                rows.push([td(METHOD_NAMES[m]), num(x.total_m, 1), num(x.ratio, 2), td(range, 'num')]);
            });
            w.appendChild(grid(['method', ['width', 'm'], ['width / B', ''], ['range', 'm']], rows));
            box.appendChild(w);
        }
        if (G.depth) {
            var d = el('div'), T = G.depth.draft_m;
            d.appendChild(el('h3', {text: 'Depth (' + eqNo('eq-2-4') + '), draft T = ' + fmt(T, 2) + ' m'}));
            var rows2 = [];
            Object.keys(METHOD_NAMES).forEach(function (m) {
                var x = G.depth[m];
                if (!x) return;
                rows2.push([td(METHOD_NAMES[m]), num(x.total_m, 2), num(x.ratio, 3)]);
                if (x.lumped) rows2.push([td(METHOD_NAMES[m] + ', lumped ratio'), num(x.lumped.total_m, 2), num(x.lumped.ratio, 3)]);
            });
            /* the risk-based figure at the design condition beside them */
            var k = critical();
            if (k && finite(ukc.ukc_required_m)) {
                var h = ship.draft_m + k.squat_m + ukc.ukc_required_m;
                rows2.push([el('td', null, [el('strong', {text: 'Risk-based (this report): T + squat + \u03b2 at the design condition'})]),
                    num(h, 2), num(h / ship.draft_m, 3)]);
            }
            d.appendChild(grid(['method', ['required water depth', 'm'], ['depth / draft', '']], rows2));
            box.appendChild(d);
        }
        c.appendChild(box);
        c.appendChild(note('Guideline depths are water depths (bed to water surface) for the design sea state of the guideline case; ' +
            'the risk-based figure uses the squat and \u03b2 of the critical segment from section 3.'));
        (G.warnings || []).forEach(function (w) { c.appendChild(el('p', {cls: 'warn', text: w})); });
    }
    function eqNo(id) {
        for (var i = 0; i < METHODS.length; i++) if (METHODS[i][0] === id) return METHODS[i][1];
        return id;
    }
    function critical() {
        var s = ukc.segments || [];
        return s[ukc.critical_segment] || null;
    }

    /* ------------------------------------------------------------ 3. single transit */

    function renderTransit() {
        var c = content('transit'), k = critical() || {};
        c.appendChild(el('p', {cls: 'lead', text: 'One transit of the ship through all ' + (ukc.segments || []).length +
            ' segments at the design condition of section 1, as the command fairway ukc computes it.'}));
        var g = el('div', {cls: 'grid2'});
        var a = el('div');
        a.appendChild(kvTable([
            ['Allowed (kc \u2265 \u03b2 in every segment)', '', yesno(ukc.allowed)],
            ['P(touch) of the transit (' + eqNo('eq-6-4') + ')', '', fmtP(ukc.p_touch_transit)],
            ['Critical segment (least margin)', '', (k.name || String(ukc.critical_segment))],
            ['Available clearance kc (' + eqNo('eq-5-1') + ')', 'm', fmt(ukc.ukc_available_m, 3)],
            ['Minimum safe clearance \u03b2 (' + eqNo('eq-5-28') + ')', 'm', fmt(ukc.ukc_required_m, 3)],
            ['Margin kc \u2212 \u03b2', 'm', fmt(ukc.margin_m, 3)],
            ['Squat (' + eqNo('eq-5-39') + ')', 'm', fmt(ukc.squat_m, 3)],
            ['Significant motion 4\u221am0 of the critical point', 'm', fmt(ukc.significant_motion_m, 3)],
            ['Extreme motion with exceedance \u03b1 (' + eqNo('eq-5-29') + ')', 'm', fmt(ukc.extreme_m, 3)],
            ['Penetration \u03b7\u0304 \u2212 \u03b2', 'm', fmt(ukc.penetration_m, 3)],
            ['Duration of the transit', 'min', fmt(ukc.duration_s / 60, 1)]
        ], 'transit-summary'));
        g.appendChild(a);
        g.appendChild(el('div', null, [note('kc: the available clearance after squat; \u03b2: the clearance that gives each segment its equal share of \u03b1 (' +
            eqNo('eq-6-4') + '); the transit is allowed when kc \u2265 \u03b2 in every segment. P(touch) below 1e-300 is 0 in double precision.')]));
        c.appendChild(g);
        var b = el('div');
        b.appendChild(el('h3', {text: 'Per segment'}));
        b.appendChild(grid(['segment', ['depth', 'm'], ['h/T', ''], ['squat', 'm'], ['kc', 'm'], ['\u03b2', 'm'], ['margin', 'm'], ['P(touch)', ''], 'allowed'],
            (ukc.segments || []).map(function (s) {
                return [td(s.name || ''), num(s.water_depth_m, 2), num(s.depth_draft_ratio, 3), num(s.squat_m, 3), num(s.ukc_available_m, 3),
                    num(s.ukc_required_m, 3), num(s.margin_m, 3), td(fmtP(s.p_touch, true), 'num'), el('td', null, [yesno(s.allowed)])];
            })));
        c.appendChild(b);
    }

    /* ------------------------------------------------------------ 4. policy */

    function renderPolicy() {
        var c = content('policy'), P = R.policy;
        if (!P) return;
        c.appendChild(el('p', {cls: 'lead', text: 'For every sea state of the grid (modified Pierson\u2013Moskowitz, ' + eqNo('eq-5-38') +
            '): is the transit allowed at draft ' + fmt(P.draft_m, 2) + ' m, ' + fmt(P.speed_kn, 1) + ' kn and water level ' +
            fmt(P.water_level_m, 2) + ' m (\u03b1 = ' + fmtSig(P.alpha, 3) + ')? Cells: the required water-depth/draft ratio; ' +
            'green allowed, red refused (' + eqNo('policy') + ').'}));
        var hs = P.hs_m || [], tz = P.tz_s || [], cells = P.cells || [];
        var heads = [];
        cells.forEach(function (x) { if (heads.indexOf(x.heading_deg) < 0) heads.push(x.heading_deg); });
        function cell(i, j, h) {
            for (var q = 0; q < cells.length; q++) {
                var x = cells[q];
                if (x.hs_m === hs[i] && x.tz_s === tz[j] && x.heading_deg === h) return x;
            }
            return null;
        }
        heads.forEach(function (h) {
            c.appendChild(el('h3', {text: 'Required depth/draft, heading ' + fmt(h, 0) + '\u00b0 (PIANC lumped ratio and USACE beside)'}));
            var t = el('table', {cls: 'heat', id: 'policy-heat'});
            var hr = el('tr', null, [el('th', null, ['Hs', unit('m'), ' \\ Tz', unit('s')])]);
            tz.forEach(function (v) { hr.appendChild(el('th', {cls: 'num', text: fmt(v, 1)})); });
            hr.appendChild(el('th', {text: 'PIANC'}));
            hr.appendChild(el('th', {text: 'USACE allowance [m]'}));
            t.appendChild(hr);
            hs.forEach(function (v, i) {
                var tr = el('tr', null, [el('th', {cls: 'num', text: fmt(v, 2)})]);
                var first = null;
                tz.forEach(function (w, j) {
                    var x = cell(i, j, h);
                    if (!first) first = x;
                    var txt = x ? fmt(x.required_depth_ratio, 3) : '\u2013';
                    tr.appendChild(el('td', {cls: x ? (x.allowed ? 'allowed' : 'refused') : '', text: txt,
                        title: x ? 'beta/Hs ' + fmt(x.beta_over_hs, 3) + ', max draft ' + fmt(x.max_draft_m, 2) + ' m' : ''}));
                });
                tr.appendChild(el('td', {cls: 'num', text: first ? fmt(first.pianc_depth_ratio, 2) : '\u2013'}));
                tr.appendChild(el('td', {cls: 'num', text: first ? fmt(first.usace_allowance_m, 2) : '\u2013'}));
                t.appendChild(tr);
            });
            c.appendChild(t);
            c.appendChild(el('p', {cls: 'legend'}, [el('span', {cls: '', style: 'background:#d8f0dd', text: 'allowed'}),
                el('span', {style: 'background:#f7d4cf', text: 'refused'}), '\u2013 : no finite value (e.g. no clearance left)']));
        });
        (P.warnings || []).forEach(function (w) { c.appendChild(el('p', {cls: 'warn', text: w})); });
    }

    /* ------------------------------------------------------------ 5. simulation */

    function renderSimulation() {
        var c = content('simulation'), O = R.optimize, sc = R.simulation_case || {};
        if (!O) { c.appendChild(note('The project has no simulation case (or the report was made with --no-simulation).')); return; }
        var inp = O.inputs || {}, sim = sc.simulation || {};
        c.appendChild(el('p', {cls: 'lead', text: 'Lifetime simulation of the channel (' + eqNo('ch-6') + '): ' + inp.replications +
            ' replications of ' + inp.days + ' days for every scenario of bed level \u00d7 speed \u00d7 ships per year; costs by ' +
            eqNo('eq-2-7') + '. The optimum is the least-cost bed level for each speed and traffic.'}));
        var sc0 = O.scenarios || [];
        var beds = [], speeds = [], ships = [];
        sc0.forEach(function (s) {
            if (beds.indexOf(s.bed_level_m) < 0) beds.push(s.bed_level_m);
            if (speeds.indexOf(s.speed_kn) < 0) speeds.push(s.speed_kn);
            if (ships.indexOf(s.ships_per_year) < 0) ships.push(s.ships_per_year);
        });
        function find(b, v, n) {
            for (var i = 0; i < sc0.length; i++) {
                var s = sc0[i];
                if (s.bed_level_m === b && s.speed_kn === v && s.ships_per_year === n) return s;
            }
            return null;
        }
        var opt = O.optimum || [];
        c.appendChild(el('h3', {text: 'Optimum: least-cost bed level [m below chart datum] and total cost'}));
        var t = el('table', {id: 'optimum'});
        var hr = el('tr', null, [el('th', {text: 'ships per year \\ speed'})]);
        speeds.forEach(function (v) { hr.appendChild(el('th', {cls: 'num'}, [fmt(v, 1), unit('kn')])); });
        t.appendChild(hr);
        ships.forEach(function (n) {
            var tr = el('tr', null, [el('th', {cls: 'num', text: String(n)})]);
            speeds.forEach(function (v) {
                var o = null;
                opt.forEach(function (x) { if (x.speed_kn === v && x.ships_per_year === n) o = x; });
                tr.appendChild(td(o ? fmt(o.bed_level_m, 1) + ' m, ' + usd(o.cost_total_usd) : '\u2013', 'num'));
            });
            t.appendChild(tr);
        });
        c.appendChild(t);
        var n0 = ships.indexOf(sim.ships_per_year) >= 0 ? sim.ships_per_year : ships[Math.floor(ships.length / 2)];
        c.appendChild(el('h3', {text: 'Total cost against bed level at ' + n0 + ' ships per year (waiting h per ship in brackets)'}));
        var rows = beds.map(function (b) {
            return [el('th', {cls: 'num', text: fmt(b, 1)})].concat(speeds.map(function (v) {
                var s = find(b, v, n0);
                var best = opt.some(function (x) { return x.speed_kn === v && x.ships_per_year === n0 && x.bed_level_m === b; });
                return td(s ? usd(s.cost_total_usd) + ' (' + fmt(s.waiting_h_per_ship_mean, 1) + ' h)' : '\u2013', 'num' + (best ? ' best' : ''));
            }));
        });
        c.appendChild(grid([['bed level', 'm']].concat(speeds.map(function (v) { return [fmt(v, 1) + ' kn', 'USD']; })), rows, 'sim-cost'));
        c.appendChild(note('Costs: waiting + top-up (lighter loading) + dredging from the existing bed; the highlighted cell is the optimum of its column. ' +
            '\u00b1 figures (95% confidence half-widths) are in results.json (optimize.scenarios[].cost_total_usd_ci95).'));
        (O.warnings || []).forEach(function (w) { c.appendChild(el('p', {cls: 'warn', text: w})); });
    }

    /* ------------------------------------------------------------ 7. methods */

    function renderMethods() {
        var c = content('methods');
        c.appendChild(el('h3', {text: 'Validity warnings'}));
        var ws = [];
        function add(src, list) { (list || []).forEach(function (w) { ws.push([src, w]); }); }
        add('transit', ukc.warnings);
        add('policy', R.policy && R.policy.warnings);
        add('guidelines', R.guideline && R.guideline.warnings);
        add('simulation', R.optimize && R.optimize.warnings);
        if (!ws.length) c.appendChild(note('None.'));
        var ul = el('ul', {id: 'warnings'});
        ws.forEach(function (w) {
            var id = warningLink(w[1]);
            ul.appendChild(el('li', {cls: 'warn'}, [el('strong', {text: w[0] + ': '}), w[1], id ? ' \u2192 ' : null, id ? eqLink(id, eqNo(id)) : null]));
        });
        c.appendChild(ul);
        c.appendChild(el('h3', {text: 'Assumptions'}));
        var as = el('ul');
        [R.project && R.project.note, tc.note, R.guideline_case && R.guideline_case.description, R.simulation_case && R.simulation_case.note]
            .forEach(function (t) { if (t) as.appendChild(el('li', {text: t})); });
        as.appendChild(el('li', {text: 'The what-if panel (section 6) uses the closed-form transfer functions, the modified Pierson\u2013Moskowitz sea and the default squat, as the transit case of this report; a case with an RAO table is not supported there yet (docs/report.md).'}));
        c.appendChild(as);
        c.appendChild(el('h3', {text: 'Methods and their equations (thesis Quy 2008; implemented forms in docs/method.md)'}));
        var dl = el('dl', {cls: 'methods'});
        METHODS.forEach(function (m) {
            dl.appendChild(el('dt', {id: m[0]}, [m[1] + ' \u2014 ' + m[2]]));
            dl.appendChild(el('dd', {text: m[3]}));
        });
        c.appendChild(dl);
    }

    /* ------------------------------------------------------------ charts */

    function placeCharts() {
        var figs = document.querySelectorAll('#fw-charts figure.chart');
        for (var i = 0; i < figs.length; i++) {
            var box = document.querySelector('#' + figs[i].getAttribute('data-section') + ' .charts');
            if (box) box.appendChild(figs[i]);
        }
        (R.charts || []).forEach(function (c) {
            var box = c.skipped && document.querySelector('#' + c.section + ' .charts');
            if (box) box.appendChild(el('p', {cls: 'note', text: 'Chart ' + c.name + ' not drawn: ' + c.skipped + '.'}));
        });
    }

    /* ------------------------------------------------------------ 6. what-if */

    var W = window.fairwayWhatif = {times: [], wasmTimes: [], ready: false, last: null, error: null, recomputes: 0};

    function whatif() {
        var status = document.getElementById('wi-status');
        var form = document.getElementById('wi-form');
        var rao = (tc.rao && tc.rao.source) || 'closed-form';
        var WR = R.whatif_rao || null; /* the transfer-function table of a table or strip case (fairway report) */
        if (rao !== 'closed-form' && !WR) {
            status.textContent = 'This case uses "' + rao + '" transfer functions but the report holds no table for the panel (results.whatif_rao; docs/report.md).';
            status.className = 'status error';
            return;
        }
        var T0 = ship.draft_m, minDepth = Infinity, maxDepth = -Infinity;
        segs.forEach(function (s) { minDepth = Math.min(minDepth, s.depth_below_datum_m); maxDepth = Math.max(maxDepth, s.depth_below_datum_m); });
        /* the table's ranges bound the sliders: speed, direction, and the depth through the water level and the draft */
        var TR = WR ? WR.ranges || {} : null, RT = null;
        function floorTo(v, q) { return Math.floor(v / q + 1e-9) * q; }
        function ceilTo(v, q) { return Math.ceil(v / q - 1e-9) * q; }
        function r2(v) { return Number(v.toFixed(2)); }
        var lim = {speed: [0.5, 20], dir: [0, 180], draft: [1, Math.max(2, Math.floor((minDepth + 8) * 10) / 10)], wl: [-5, 8]};
        if (WR) {
            var TD = WR.draft_m || T0;
            if (TR.speed_kn) lim.speed = [r2(ceilTo(TR.speed_kn.min, 0.1)), r2(floorTo(TR.speed_kn.max, 0.1))];
            if (TR.heading_deg) lim.dir = [Math.ceil(TR.heading_deg.min - 1e-9), Math.floor(TR.heading_deg.max + 1e-9)];
            if (TR.depth_draft_ratio && finite(TR.depth_draft_ratio.min)) {
                var rmax = finite(TR.depth_draft_ratio.max) ? TR.depth_draft_ratio.max : Infinity;
                RT = {min: TR.depth_draft_ratio.min, max: rmax};
                var wl0 = tc.water_level_m;
                /* the design draft at any water level, and any draft at the design water level, stay inside the table */
                lim.wl = [Math.max(-5, r2(ceilTo(RT.min * T0 - minDepth, 0.01))), Math.min(8, finite(rmax) ? r2(floorTo(rmax * T0 - maxDepth, 0.01)) : 8)];
                lim.draft = [finite(rmax) ? r2(ceilTo((maxDepth + wl0) / rmax, 0.05)) : 1, r2(floorTo((minDepth + wl0) / RT.min, 0.05))];
            }
            var ds = WR.strip;
            document.getElementById('wi-rao').textContent = 'Transfer functions: ' + (WR.source === 'strip' ? 'strip theory' : 'the "' + WR.source + '" table') +
                ' for the design draft T₀ = ' + fmt(TD, 2) + ' m, tabulated at ' + WR.speed_m_s.length + ' speeds (' + fmt(TR.speed_kn.min, 1) + '–' +
                fmt(TR.speed_kn.max, 1) + ' kn), ' + WR.heading_rad.length + ' headings (' + fmt(TR.heading_deg.min, 0) + '–' + fmt(TR.heading_deg.max, 0) +
                '°), ' + WR.omega_rad_s.length + ' frequencies (' + fmt(TR.omega_rad_s.min, 2) + '–' + fmt(TR.omega_rad_s.max, 2) + ' rad/s)' +
                (RT ? ' and ' + WR.depth_m.length + ' depths (h/T₀ ' + fmt(RT.min, 2) + '–' + fmt(RT.max, 2) + ')' : ' (no depth axis)') +
                (ds ? ', ' + ds.n_stations + ' stations, ' + ds.n_panels + ' panels per half section' : '') +
                ', interpolated between the nodes (docs/rao_tables.md). The transfer functions stay the design draft’s, read at the actual h/T of each segment; ' +
                'squat and clearance follow the draft. Values outside the table are refused. Section 3 used its own table at the case’s exact depths, ' +
                'so at the design condition the panel differs from it by the interpolation between depth nodes.';
        }
        function within(k) { return {min: lim[k][0], max: lim[k][1]}; }
        var design = {
            hs: (tc.sea || {}).hs_m, tz: (tc.sea || {}).tz_s, dir: ukc.heading_deg,
            speed: tc.transit && finite(tc.transit.speed_kn) ? tc.transit.speed_kn : ukc.speed_kn,
            draft: T0, wl: tc.water_level_m, alpha: (tc.criterion || {}).alpha
        };
        var FIELDS = [
            {k: 'hs', label: 'Significant wave height Hs', u: 'm', min: 0.05, max: 6, step: 0.05, d: 2},
            {k: 'tz', label: 'Zero-crossing period Tz', u: 's', min: 2, max: 20, step: 0.1, d: 1},
            {k: 'dir', label: 'Wave direction relative to the ship', u: '\u00b0', min: lim.dir[0], max: lim.dir[1], step: 1, d: 0,
                hint: '0 following, 90 beam, 180 head seas' + (WR ? ' (the table\u2019s range)' : '')},
            {k: 'speed', label: 'Speed through the water', u: 'kn', min: lim.speed[0], max: lim.speed[1], step: 0.1, d: 1},
            {k: 'draft', label: 'Draft T', u: 'm', min: lim.draft[0], max: lim.draft[1], step: 0.05, d: 2,
                hint: WR ? 'squat and clearance follow the draft; the transfer functions are the design draft\u2019s at the actual h/T'
                    : 'the closed-form RAO and the squat follow the draft'},
            {k: 'wl', label: 'Water level above chart datum', u: 'm', min: lim.wl[0], max: lim.wl[1], step: 0.01, d: 2},
            {k: 'alpha', label: 'Acceptable P(touch) per transit \u03b1', u: '', min: 1e-8, max: 0.1, log: true, d: 0,
                hint: 'slider in log10 \u03b1; type e.g. 3e-5'}
        ];
        var state = {}, inputs = {};
        FIELDS.forEach(function (f) { state[f.k] = design[f.k]; });
        (function () {
            /* a design value outside the table's range (it cannot start there) */
            FIELDS.forEach(function (f) { if (!(state[f.k] >= f.min && state[f.k] <= f.max)) state[f.k] = Math.min(f.max, Math.max(f.min, state[f.k])); });
        }());

        /* the controls */
        FIELDS.forEach(function (f) {
            var id = 'wi-' + f.k;
            var rng = el('input', {type: 'range', id: id + '-range', 'aria-label': f.label + ' slider',
                min: f.log ? Math.log10(f.min) : f.min, max: f.log ? Math.log10(f.max) : f.max, step: f.log ? 0.05 : f.step});
            var box = el('input', {type: 'number', id: id, inputmode: 'decimal', 'aria-describedby': id + '-msg' + (f.hint ? ' ' + id + '-hint' : ''),
                min: f.min, max: f.max, step: f.log ? 'any' : f.step});
            var msg = el('span', {cls: 'msg', id: id + '-msg', role: 'alert', 'aria-live': 'polite'});
            var lab = el('label', {for: id}, [f.label, f.u ? unit(f.u) : null]);
            var kids = [lab, el('div', {cls: 'row'}, [rng, box])];
            if (f.hint) kids.push(el('span', {cls: 'hint', id: id + '-hint', text: f.hint + '; range ' + rangeText(f)}));
            else kids.push(el('span', {cls: 'hint', text: 'range ' + rangeText(f)}));
            kids.push(msg);
            form.appendChild(el('div', {cls: 'field'}, kids));
            inputs[f.k] = {f: f, rng: rng, box: box, msg: msg};
            rng.addEventListener('input', function () {
                var v = f.log ? Math.pow(10, Number(rng.value)) : Number(rng.value);
                if (f.log) v = Number(v.toPrecision(3));
                box.value = show(f, v);
                setMsg(f.k, '');
                state[f.k] = v;
                recompute(f.k);
            });
            box.addEventListener('input', function () { typed(f.k, false); });
            box.addEventListener('change', function () { typed(f.k, true); });
            box.addEventListener('keydown', function (e) { if (e.key === 'Enter') { e.preventDefault(); typed(f.k, true); } });
        });
        form.addEventListener('submit', function (e) { e.preventDefault(); });
        function rangeText(f) { return f.log ? f.min.toExponential(0) + ' to ' + f.max : f.min + ' to ' + f.max + (f.u ? ' ' + f.u : ''); }
        function show(f, v) { return f.log ? v.toExponential(2).replace(/\.?0+e/, 'e') : String(Number(v.toFixed(Math.max(f.d, 2)))); }
        function setMsg(k, text) {
            var i = inputs[k];
            i.msg.textContent = text;
            if (text) i.box.setAttribute('aria-invalid', 'true'); else i.box.removeAttribute('aria-invalid');
        }
        function syncControls() {
            FIELDS.forEach(function (f) {
                var i = inputs[f.k], v = state[f.k];
                i.box.value = show(f, v);
                i.rng.value = f.log ? Math.log10(v) : v;
            });
        }
        /* a typed value: refused with a message when not a number or out of range; the last result stays */
        function typed(k, final) {
            var i = inputs[k], f = i.f, s = i.box.value.trim();
            var v = s === '' ? NaN : Number(s);
            if (!finite(v)) {
                if (final || s !== '') setMsg(k, 'Not a number: enter a value from ' + rangeText(f) + '. The result shown is for ' + show(f, state[k]) + '.');
                return;
            }
            if (v < f.min || v > f.max) {
                setMsg(k, 'Out of range: ' + s + ' is outside ' + rangeText(f) + '. The result shown is for ' + show(f, state[k]) + '.');
                return;
            }
            setMsg(k, '');
            state[k] = v;
            i.rng.value = f.log ? Math.log10(v) : v;
            recompute(k);
        }

        /* the URL fragment */
        function readHash() {
            var h = (location.hash || '').replace(/^#/, '');
            if (!h) return false;
            var any = false;
            h.split('&').forEach(function (kv) {
                var p = kv.split('='), k = decodeURIComponent(p[0] || ''), v = Number(decodeURIComponent(p[1] || ''));
                var i = inputs[k];
                if (i && finite(v) && v >= i.f.min && v <= i.f.max) { state[k] = v; any = true; }
            });
            return any;
        }
        function hashOf() {
            return '#' + FIELDS.map(function (f) { return f.k + '=' + encodeURIComponent(String(state[f.k])); }).join('&');
        }
        /* the address is updated once the input settles (Chromium throttles rapid history updates) */
        var hashTimer = 0;
        function scheduleHash() {
            if (hashTimer) clearTimeout(hashTimer);
            hashTimer = setTimeout(function () { hashTimer = 0; writeHash(); }, 150);
        }
        function writeHash() {
            var h = hashOf();
            if (location.hash === h) return;
            try { history.replaceState(null, '', h); } catch (e) { location.replace(h); }
        }

        var out = document.getElementById('wi-out'), timeOut = document.getElementById('wi-time'), chartBox = document.getElementById('wi-chart');
        var fw = null;

        function recompute(changed) {
            if (!fw) return;
            var t0 = performance.now();
            var opts = {
                ship: {lpp_m: ship.lpp_m, beam_m: ship.beam_m, draft_m: state.draft, block_coefficient: ship.block_coefficient,
                    critical_point_x_m: ship.critical_point_x_m},
                segments: segs, water_level_m: state.wl, speed_kn: state.speed, heading_deg: state.dir,
                hs_m: state.hs, tz_s: state.tz, alpha: state.alpha, arrays: true
            };
            if (tc.omega_rad_s) opts.omega_rad_s = tc.omega_rad_s;
            if (tc.transit && finite(tc.transit.duration_s)) opts.duration_s = tc.transit.duration_s;
            if (tab) {
                opts.rao_table = tab;
                opts.rao_table_draft_m = WR.draft_m || T0;
                if (!tc.omega_rad_s) opts.omega_rad_s = {min: WR.omega_rad_s[0], max: WR.omega_rad_s[WR.omega_rad_s.length - 1], n: 300};
                var bad = depthOutside();
                if (bad) {
                    var kk = changed === 'draft' ? 'draft' : 'wl';
                    setMsg(kk, bad + ' The result shown is for the last valid input.');
                    W.error = {ok: false, field: 'depth_m', message: bad};
                    return;
                }
            }
            var r = fw.transit(opts);
            var tw = performance.now() - t0;
            if (!r.ok) {
                /* refused by the core: message beside the field it names (else the changed one); the last result stays */
                var k = fieldOf(r.field) || changed || 'hs';
                setMsg(k, 'Refused by the model: ' + (r.field ? r.field + ': ' : '') + r.message + '. The result shown is for the last valid input.');
                W.error = r;
                return;
            }
            var tg = performance.now();
            var gl = fw.guideline({ship: {lpp_m: ship.lpp_m, beam_m: ship.beam_m, draft_m: state.draft}, speed_kn: state.speed,
                hs_m: state.hs, channel_type: policyChannelType()});
            FIELDS.forEach(function (f) { if (inputs[f.k].msg.textContent.indexOf('Refused by the model') === 0) setMsg(f.k, ''); });
            W.error = null;
            var tr = performance.now();
            render(r, gl);
            var th2 = performance.now();
            scheduleHash();
            var dt = performance.now() - t0;
            W.parts = {transit_ms: tw, guideline_ms: tr - tg, render_ms: th2 - tr, total_ms: dt};
            W.times.push(dt);
            W.wasmTimes.push(tw);
            if (W.wasmTimes.length > 200) W.wasmTimes.shift();
            if (W.times.length > 200) W.times.shift();
            W.recomputes++;
            W.last = {state: JSON.parse(JSON.stringify(state)), p_touch: r.p_touch_transit, beta_m: r.ukc_required_m, kc_m: r.ukc_available_m,
                allowed: r.allowed, ms: dt};
            var sorted = W.times.slice().sort(function (a, b) { return a - b; });
            timeOut.textContent = dt.toFixed(2) + ' ms (median of the last ' + sorted.length + ': ' +
                sorted[Math.floor(sorted.length / 2)].toFixed(2) + ' ms; goal < 16 ms)';
        }
        /* the table holds h/T0 from RT.min to RT.max: each segment's h/T must be inside (read at h T0 / T) */
        function depthOutside() {
            if (!RT) return null;
            for (var i = 0; i < segs.length; i++) {
                var h = segs[i].depth_below_datum_m + state.wl, q = h / state.draft;
                if (!(q >= RT.min * (1 - 1e-9) && q <= RT.max * (1 + 1e-9)))
                    return 'Outside the transfer-function table: h/T = ' + fmt(q, 3) + ' in segment ' + (segs[i].name || i) + ' (depth ' + fmt(h, 2) +
                        ' m, draft ' + fmt(state.draft, 2) + ' m); the table covers h/T ' + fmt(RT.min, 2) + ' to ' + fmt(RT.max, 2) + '.';
            }
            return null;
        }
        function fieldOf(f) {
            if (!f) return null;
            if (/depth_m/.test(f)) return 'wl';
            if (/hs_m/.test(f)) return 'hs';
            if (/tz_s/.test(f)) return 'tz';
            if (/alpha/.test(f)) return 'alpha';
            if (/speed/.test(f)) return 'speed';
            if (/draft|segments/.test(f)) return 'draft';
            if (/water_level/.test(f)) return 'wl';
            if (/heading/.test(f)) return 'dir';
            return null;
        }
        function policyChannelType() {
            var pc = R.policy_case || null;
            return pc && pc.policy && pc.policy.channel_type === 'inner' ? 'inner' : 'outer';
        }

        function render(r, gl) {
            var T = state.draft, minH = Infinity, usaceOk = true;
            var allow = gl.ok ? gl.usace_allowance_m : NaN;
            r.segments.forEach(function (s) {
                minH = Math.min(minH, s.water_depth_m);
                if (!(s.ukc_available_m >= allow)) usaceOk = false;
            });
            var piancRatio = gl.ok ? gl.pianc_depth_ratio : null;
            var rows = [
                ['P(touch) of the transit', '', fmtP(r.p_touch_transit), 'out-ptouch', r.p_touch_transit],
                ['Minimum safe clearance \u03b2', 'm', fmt(r.ukc_required_m, 3), 'out-beta', r.ukc_required_m],
                ['Available clearance kc (after squat ' + fmt(r.squat_m, 2) + ' m)', 'm', fmt(r.ukc_available_m, 3), 'out-kc', r.ukc_available_m],
                ['Margin kc \u2212 \u03b2', 'm', fmt(r.margin_m, 3), 'out-margin', r.margin_m],
                ['Allowed (kc \u2265 \u03b2 in every segment)', '', r.allowed ? 'yes' : 'no', 'out-allowed', r.allowed ? 1 : 0],
                ['Water depth / draft (critical segment ' + (segs[r.critical_segment] && segs[r.critical_segment].name || r.critical_segment) + ')', '',
                    fmt(r.depth_draft_ratio, 3), 'out-ratio', r.depth_draft_ratio],
                ['Significant motion of the critical point', 'm', fmt(r.significant_motion_m, 3), 'out-motion', r.significant_motion_m],
                ['PIANC 1997 lumped depth/draft ratio (allowed: h/T \u2265 ratio)', '',
                    piancRatio === null ? '\u2013' : fmt(piancRatio, 2) + (finite(minH / T) ? ' (' + (minH / T >= piancRatio ? 'allowed' : 'refused') + ')' : ''),
                    'out-pianc', piancRatio],
                ['USACE wave allowance ' + (gl.ok && finite(gl.usace_factor) ? fmt(gl.usace_factor, 1) : '') + ' Hs (allowed: kc \u2265 allowance)', 'm',
                    fmt(allow, 2) + ' (' + (usaceOk ? 'allowed' : 'refused') + ')', 'out-usace', allow],
                ['USACE required depth / draft (T + squat + allowance) / T', '', fmt((T + r.squat_m + allow) / T, 3), 'out-usace-ratio',
                    (T + r.squat_m + allow) / T]
            ];
            while (out.firstChild) out.removeChild(out.firstChild);
            rows.forEach(function (x) {
                var o = el('output', {id: x[3], 'data-value': finite(x[4]) ? String(x[4]) : '', text: x[2]});
                if (x[3] === 'out-allowed') o.className = r.allowed ? 'yes' : 'no';
                out.appendChild(el('tr', null, [th(x[0], x[1]), el('td', {cls: 'num' + (x[3] === 'out-ptouch' || x[3] === 'out-allowed' ? ' big' : '')}, [o])]));
            });
            drawChart(r);
        }

        /* transfer function and response spectrum, SVG drawn here */
        function drawChart(r) {
            var NS = 'http://www.w3.org/2000/svg', Wd = 760, Hd = 300;
            var svg = document.createElementNS(NS, 'svg');
            svg.setAttribute('viewBox', '0 0 ' + Wd + ' ' + Hd);
            function s(tag, a, text) {
                var e = document.createElementNS(NS, tag);
                for (var k in a) e.setAttribute(k, a[k]);
                if (text !== undefined) e.textContent = text;
                svg.appendChild(e);
                return e;
            }
            var w = r.omega_rad_s, wmax = w[w.length - 1], wmin = w[0];
            var smax = 0;
            for (var i = 0; i < w.length; i++) smax = Math.max(smax, r.s_wave_m2_s_per_rad[i]);
            var panels = [
                {x0: 60, title: 'Transfer function |H_z| of the critical point', ylab: '|H_z| [m/m]',
                    series: [{y: r.rao_m_per_m, c: '#0072b2', name: '|H_z|'},
                        {y: Array.prototype.map.call(r.s_wave_m2_s_per_rad, function (v) { return smax > 0 ? v / smax : 0; }), c: '#999999',
                            dash: '5 4', name: 'wave S(\u03c9) / peak'}]},
                {x0: 440, title: 'Response spectrum S_r = |H_z|\u00b2 S(\u03c9)', ylab: 'S_r [m\u00b2 s/rad]',
                    series: [{y: r.sr, c: '#d55e00', name: 'S_r'}]}
            ];
            panels.forEach(function (p) {
                var pw = 300, ph = 200, y0 = 48, ymax = 0;
                p.series.forEach(function (q) { for (var j = 0; j < q.y.length; j++) if (finite(q.y[j])) ymax = Math.max(ymax, q.y[j]); });
                if (!(ymax > 0)) ymax = 1;
                var step = niceStep(ymax / 4), nt = Math.ceil(ymax / step - 1e-9);
                ymax = nt * step;
                s('text', {x: p.x0, y: 18, 'font-size': 13, 'font-weight': 700, fill: '#1b1f24'}, p.title);
                s('rect', {x: p.x0, y: y0, width: pw, height: ph, fill: 'none', stroke: '#d0d7de'});
                for (var t = 0; t <= nt; t++) {
                    var yy = y0 + ph - t * ph / nt;
                    s('line', {x1: p.x0, x2: p.x0 + pw, y1: yy, y2: yy, stroke: '#eef1f4'});
                    s('text', {x: p.x0 - 5, y: yy + 4, 'font-size': 11, 'text-anchor': 'end', fill: '#57606a'}, tickText(t * step, step));
                }
                for (var xv = 0; xv <= wmax + 1e-9; xv += 0.5) {
                    var xx = p.x0 + (xv - wmin) / (wmax - wmin) * pw;
                    if (xx < p.x0 - 0.5) continue;
                    s('text', {x: xx, y: y0 + ph + 15, 'font-size': 11, 'text-anchor': 'middle', fill: '#57606a'}, xv.toFixed(1));
                }
                s('text', {x: p.x0 + pw / 2, y: y0 + ph + 32, 'font-size': 12, 'text-anchor': 'middle', fill: '#1b1f24'}, '\u03c9 [rad/s]');
                s('text', {x: p.x0 - 40, y: y0 - 14, 'font-size': 11, fill: '#57606a'}, p.ylab);
                p.series.forEach(function (q, qi) {
                    var d = '';
                    for (var j = 0; j < w.length; j++) {
                        if (!finite(q.y[j])) continue;
                        var px = p.x0 + (w[j] - wmin) / (wmax - wmin) * pw, py = y0 + ph - Math.min(q.y[j], ymax) / ymax * ph;
                        d += (d ? 'L' : 'M') + px.toFixed(1) + ' ' + py.toFixed(1);
                    }
                    var a = {d: d, fill: 'none', stroke: q.c, 'stroke-width': 2};
                    if (q.dash) a['stroke-dasharray'] = q.dash;
                    s('path', a);
                    s('line', {x1: p.x0 + pw - 130, x2: p.x0 + pw - 108, y1: y0 + 14 + qi * 16, y2: y0 + 14 + qi * 16, stroke: q.c, 'stroke-width': 2,
                        'stroke-dasharray': q.dash || 'none'});
                    s('text', {x: p.x0 + pw - 104, y: y0 + 18 + qi * 16, 'font-size': 11, fill: '#1b1f24'}, q.name);
                });
            });
            while (chartBox.firstChild) chartBox.removeChild(chartBox.firstChild);
            chartBox.appendChild(svg);
        }
        /* the 1-2-5 step at or above v */
        function niceStep(v) {
            var e = Math.pow(10, Math.floor(Math.log10(v))), m = v / e;
            return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * e;
        }
        function tickText(v, step) {
            if (v === 0) return '0';
            if (step >= 0.01 && step < 1e5) return v.toFixed(Math.max(0, -Math.floor(Math.log10(step) + 1e-9)));
            return v.toExponential(1);
        }

        document.getElementById('wi-reset').addEventListener('click', function () {
            FIELDS.forEach(function (f) { state[f.k] = design[f.k]; setMsg(f.k, ''); });
            syncControls();
            recompute(null);
        });
        document.getElementById('wi-copy').addEventListener('click', function () {
            var url = location.href;
            if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(url).catch(function () {});
            status.textContent = 'Link: ' + url;
        });
        window.addEventListener('hashchange', function () {
            if (location.hash !== hashOf() && readHash()) { syncControls(); recompute(null); }
        });

        readHash();
        syncControls();
        if (typeof FairwayModule === 'undefined' || typeof fairwayApi === 'undefined') {
            status.textContent = R.whatif === false ? 'This report was made with --no-whatif: the WebAssembly module is not in the page.'
                : 'The WebAssembly module is missing from this page.';
            status.className = 'status error';
            return;
        }
        var tab = null;
        fairwayApi.load(FairwayModule).then(function (f) {
            if (WR) {
                var t = f.raoTable(WR);
                if (!t.ok) {
                    status.textContent = 'The transfer-function table of results.whatif_rao was refused: ' + (t.field ? t.field + ': ' : '') + t.message;
                    status.className = 'status error';
                    return;
                }
                tab = t;
                window.addEventListener('pagehide', function () { t.free(); });
            }
            fw = f;
            status.textContent = 'fairway ' + f.version + ' (WebAssembly) ready: the inputs start at the design condition of section 1' +
                (location.hash ? ', or at the state in the address' : '') + '.';
            W.ready = true;
            recompute(null);
        }, function (e) {
            status.textContent = 'The WebAssembly module failed to load: ' + e.message;
            status.className = 'status error';
        });
    }

    /* ------------------------------------------------------------ go */

    function safe(fn, id) {
        try { fn(); } catch (e) {
            var c = content(id);
            if (c) c.appendChild(el('p', {cls: 'warn', text: 'This section could not be drawn: ' + e.message}));
            throw e;
        }
    }
    document.getElementById('subtitle').textContent = 'fairway ' + R.fairway_version + ' \u2014 risk-based design of an approach channel (Quy 2008). ' +
        'Project file: ' + ((R.project && R.project.file) || '');
    document.getElementById('footer').textContent = 'Generated by fairway ' + R.fairway_version + ' (fairway report). Every number on this page is in results.json; the charts are in charts/ as PNG and SVG.';
    placeCharts();
    safe(renderProject, 'project');
    safe(renderGuidelines, 'guidelines');
    safe(renderTransit, 'transit');
    safe(renderPolicy, 'policy');
    safe(renderSimulation, 'simulation');
    safe(renderMethods, 'methods');
    whatif();
}());
