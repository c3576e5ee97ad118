# workbench: es
# Las ventanas del banco de trabajo: el mapa de barrido, la sintonización automática, la robustez, el
# interior del observador y su ley. Los identificadores y las matemáticas quedan como están.

## Los títulos de las ventanas y los textos emergentes de la barra superior

workbench-window-sweep-map = Mapa de barrido
workbench-window-sweep-map-hover = una métrica sobre una rejilla de dos parámetros, calculada en segundo plano
workbench-window-auto-tune = Sintonización automática
workbench-window-auto-tune-hover = minimizar una métrica sobre las ganancias elegidas, con límites sobre otras
workbench-window-robustness = Robustez
workbench-window-robustness-hover = cada controlador sobre plantas muestreadas: las envolventes de e y tau, la dispersión de una métrica, la peor planta
workbench-window-inside-the-observer = Dentro del observador
workbench-window-inside-the-observer-hover = dentro del observador difuso: funciones de pertenencia, pesos, las reglas más fuertes de d_hat, V(t); sigue el instante seleccionado en la línea de tiempo
workbench-window-your-law = Tu ley
workbench-window-your-law-hover = escribir una ley de control en Rhai y ejecutarla junto a las demás, como '{ $script }'
workbench-window-record-a-lesson = Grabar una lección
workbench-window-keys = Teclas

## Los botones de inicio de los trabajos, Cancelar y el estado de un trabajo

workbench-sweep-start = Calcular mapa
workbench-sweep-start-hover = una ejecución por celda a lo largo del horizonte, en segundo plano: en nativo en hilos, en el navegador en Web Workers (todos los núcleos mientras está en pausa), o en una porción de cada fotograma donde no los hay
workbench-tune-start = Sintonizar
workbench-tune-start-hover = Nelder-Mead desde la configuración en vivo; una ejecución que diverge o rompe un límite es infactible y la búsqueda se aleja de ella
workbench-robust-start = Ejecutar las plantas
workbench-robust-start-hover = cada controlador marcado sobre la planta nominal y sobre cada planta muestreada, a lo largo del horizonte, en segundo plano: en nativo en hilos, en el navegador en Web Workers, o en una porción de cada fotograma donde no los hay
workbench-cancel = Cancelar
workbench-state-computing = calculando
workbench-state-running = en ejecución
workbench-state-tuning = sintonizando
workbench-state-checking = sintonizado, comprobando
workbench-state-cancelled = cancelado
workbench-state-stopped = detenido
workbench-state-done = terminado
workbench-progress-runs = { $state }: { $done } / { $total } ejecuciones, { $seconds } s en { $runner }
workbench-progress-points = { $state }: { $done } / { $total } puntos, { $seconds } s en { $runner }
workbench-runner-threads = hilos
workbench-runner-workers =
    { $count ->
        [one] { $count } worker
       *[other] { $count } workers
    }
workbench-runner-frames = los fotogramas de esta página
workbench-no-workers-hover = README, "The web build": los workers de la página y qué ocurre sin ellos

## Las palabras comunes de los formularios

workbench-controller = controlador
workbench-metric = métrica
workbench-plants = plantas
workbench-seed = semilla
workbench-joint = articulación
workbench-log = escala log.
workbench-range-from = desde{" "}
workbench-range-to = hasta{" "}

## Las etiquetas cortas de los campos ajustables, con sus unidades


## El mapa de barrido

workbench-sweep-same-parameters = elige dos parámetros distintos
workbench-sweep-runs-of = { $count } ejecuciones de { $horizon } s
workbench-sweep-no-map = todavía no hay mapa
workbench-sweep-loaded = celda del mapa cargada: { $x } = { $x_value }, { $y } = { $y_value }
workbench-sweep-not-live = { $controller } no está entre las ejecuciones en vivo: el mapa lo ejecuta igualmente con esta configuración
workbench-sweep-log-hover = celdas espaciadas uniformemente en escala logarítmica (un intervalo positivo)
workbench-sweep-cells-suffix = {" "}celdas
workbench-sweep-no-workers = No hay workers de lotes ({ $why }): el mapa se calcula en una porción de cada fotograma, más despacio.
workbench-sweep-stopped-incomplete = los hilos del barrido se detuvieron antes de completar el mapa
workbench-map-legend = gris tachado: divergió   anillo blanco: el predictor del paso lo rechaza   oscuro: no medido o no válido
workbench-map-not-computed = todavía sin calcular
workbench-map-unmeasured = { $controller } no mide esta métrica
workbench-map-diverged = divergió en t = { $time } s: { $reason }
workbench-map-invalid = no es un ajuste válido: { $message }
workbench-map-peak-tau = |tau| máximo = { $peak } N m
workbench-map-rejected = el predictor del paso rechaza este ajuste
workbench-map-click = clic: cargar este ajuste en las ejecuciones en vivo

## La sintonización automática

workbench-tune-no-parameter = elige al menos un parámetro
workbench-tune-points-at-most = puntos como máximo
workbench-tune-runs-at-most = ejecuciones como máximo
workbench-tune-minimise = minimizar, en la peor articulación,
workbench-tune-subject-to = sujeto a, en cada articulación:
workbench-tune-over-ranges = sobre (intervalos de búsqueda):
workbench-tune-robust = sobre plantas inciertas
workbench-tune-robust-hover = cada punto se ejecuta sobre las mismas plantas muestreadas: el coste es un estadístico de sus costes, y los límites deben cumplirse en cada planta
workbench-tune-statistic = estadístico
workbench-tune-corners = esquinas
workbench-tune-corners-hover = las esquinas de la caja uniforme entre las plantas, donde un efecto que crece con un parámetro es máximo
workbench-tune-remove = quitar
workbench-tune-add-limit = añadir un límite
workbench-tune-stopped = la sintonización se detuvo de forma inesperada
workbench-tune-over-plants = {" "}({ $statistic } sobre { $count } plantas)
workbench-tune-best = mejor { $cost }{ $over } = { $best } (inicio { $start }, { $ratio }x menor)
workbench-tune-at-edge = en el borde de su intervalo: { $fields } (un intervalo más amplio podría encontrar algo mejor)
workbench-tune-none-feasible = aún no hay ningún ajuste factible (inicio { $cost } = { $start })
workbench-tune-evaluating-start = evaluando el inicio
workbench-tune-apply-pin = Aplicar y fijar
workbench-tune-apply-pin-hover = fijar la configuración de partida y la sintonizada como diseños, comparadas, y ejecutar la sintonizada en vivo
workbench-tune-applied = se aplicó la configuración sintonizada ({ $ratio }x menor { $cost }), comparada con el inicio
workbench-tune-fresh-plants = { $count } plantas nuevas (semilla { $seed })
workbench-tune-checking = comprobando el inicio y el mejor en { $plants }
workbench-tune-check-failed = la comprobación en { $plants } falló: { $why }
workbench-tune-fresh-compared = inicio { $start }, mejor { $best } ({ $ratio }x menor)
workbench-tune-fresh-outcomes = inicio { $start }, mejor { $best }
workbench-tune-fresh-result = en { $plants }: peor { $cost } { $compared }, comprobado en { $seconds } s en { $runner }
workbench-tune-fresh-held = todos los límites se cumplieron en todas las plantas nuevas
workbench-tune-fresh-fails = el mejor falla en { $failed } de { $samples } plantas nuevas: { $why }
workbench-tune-diverged = divergió ({ $reason })
workbench-tune-not-measured = no medido

## Las ejecuciones de robustez

workbench-robust-no-controller = marca un controlador que tengan las ejecuciones en vivo
workbench-robust-no-runs = todavía no hay ejecuciones
workbench-robust-fields = campos inciertos de la planta, uno por línea (LOW..HIGH uniforme, MEAN~SD normal):
workbench-robust-fields-hover = los campos: { $fields }
workbench-robust-envelope-error = error de posición de la articulación { $joint } sobre { $plants } plantas: bandas mín-máx y 5-95%, la ejecución de la planta nominal como línea
workbench-robust-envelope-torque = par de la articulación { $joint } sobre { $plants } plantas: bandas mín-máx y 5-95%, la ejecución de la planta nominal como línea
workbench-robust-table-maximises = { $metric } sobre las plantas (peor articulación), y la planta que la maximiza:
workbench-robust-table-minimises = { $metric } sobre las plantas (peor articulación), y la planta que la minimiza:
workbench-robust-min = mín
workbench-robust-max = máx
workbench-robust-diverged = divergentes
workbench-robust-load = cargar planta { $plant }
workbench-robust-load-hover = ejecutar esta planta en vivo: la configuración que la reproduce
workbench-robust-loaded = cargada la peor planta de { $controller } para { $metric }: planta { $plant } de la semilla { $seed }

## Dentro del observador

workbench-observer-none = no se ejecuta ninguna ley con observador: añade L2 + difuso adaptativo o convencional
workbench-observer-at-snapshot = en t = { $at } s, la última instantánea no posterior al instante seleccionado ({ $scrubbed } s; una cada { $every } s)
workbench-observer-live = en vivo, t = { $time } s
workbench-observer-no-state = no se guardó estado del observador para este instante
workbench-observer-summary = { $when }; { $rules } reglas por articulación, beta = { $beta }, |W| = { $norm }
workbench-observer-joint = articulación { $joint }
workbench-observer-rule = regla ({ $row }, { $column }): { $contribution } = { $weight } x { $activation }
workbench-observer-strongest = las { $strongest } más fuertes dan { $shown }; las otras { $others } reglas, { $rest }
workbench-observer-beyond-span = {" "}(fuera del intervalo)
workbench-observer-weights-columns = W; columnas { $input }
workbench-observer-weights-hover = los pesos de las { $rules } reglas, filas las funciones de pertenencia de la primera entrada, columnas las de la segunda; rojo positivo, azul negativo, el |w| más fuerte = { $strongest }; recuadrada: la regla más activa
workbench-observer-conventional = { $count } pesos (m^(2n), sobre las entradas de todas las articulaciones): de { $low } a { $high }
workbench-observer-energy = V(t) = 1/2 s' M s + |W|^2 / (2 beta) (tomando W* = 0), 1/2 s' M s con la M de la planta real, y 1/2 s' M0 s con la M0 nominal del controlador
workbench-observer-scrubbed = instante seleccionado

## Tu ley

workbench-law-apply = Aplicar (Ctrl+Intro)
workbench-law-apply-hover = ejecutar esta ley como '{ $script }' junto a las demás; todas las ejecuciones reinician desde t = 0
workbench-law-apply-disabled = la ley no compila: mira la línea marcada
workbench-law-observer = observador a su lado (x.dhat)
workbench-law-observer-hover = el observador difuso adaptativo por articulación se ejecuta junto al script y le entrega su estimación; el par es solo del script
workbench-law-start-from = Partir de:
workbench-law-template-hover = sustituir el texto por la plantilla '{ $template }' (puedes volver atrás)
workbench-law-back = volver a tu texto
workbench-law-back-hover = el texto anterior a la última plantilla
workbench-law-heading = La ley, en Rhai: fn control(x) devuelve el par
workbench-law-compiles-applied = compila; esta es la ley que se ejecuta como '{ $script }'
workbench-law-compiles-edited = compila; editada desde que se aplicó (Aplicar para ejecutar este texto)
workbench-law-compiles = compila; Aplicar para ejecutarla junto a las otras leyes
workbench-law-help = Lo que recibe la ley y lo que devuelve
workbench-law-help-called = fn control(x) se llama en cada periodo de control (el de la configuración).
workbench-law-help-state = x.t, x.dt; x.q, x.dq (medidas); x.qd, x.dqd, x.ddqd (referencia); x.e = q - qd, x.de, x.s = de + c e;
workbench-law-help-model = x.M, x.C (filas) y x.G: el modelo nominal en (q, q'); x.gains: c, kp, kd, k, boundary_layer, lambda, beta de los deslizadores;
workbench-law-help-dhat = x.dhat con el observador a su lado; x.state: lo que la última llamada devolvió como estado (vacío en t = 0).
workbench-law-help-return = Devuelve tau (un array, un número por articulación), o { $map }.
workbench-law-help-signals = Hasta cuatro señales se dibujan en la gráfica "{ $plot }" (el menú gráficas) y se exportan como script_NAME.
workbench-law-help-helpers = Funciones auxiliares: add(a, b), sub(a, b), scale(k, a), mul(M, v), dot(a, b), norm(a), zeros(n), transpose(M).
workbench-law-help-limit = Cada llamada está limitada a 100 000 operaciones: una ley que entra en un bucle infinito detiene su ejecución indicando el motivo.

## El registro grabado: el registro de un brazo real, su fricción ajustada y la planta que da

workbench-window-recorded-log = Registro grabado
workbench-log-open = Abrir un registro…
workbench-log-open-hover = un registro grabado por un brazo real: un CSV simple (t, q1.., dq1.. opcional, tau1..), la grabación RTDE de UR o un archivo MCAP de sensor_msgs/JointState. O suéltalo en la ventana
workbench-log-fit-again = Ajustar de nuevo con esta configuración
workbench-log-fit-again-hover = el residuo, el ajuste y el observador reproducido frente al brazo de la configuración en vivo
workbench-log-none = aún no hay registro: abre uno, o suelta un CSV en la ventana
workbench-log-refused = { $origin } no se lee: { $error }
workbench-log-summary = { $origin }: registro { $format }, { $joints } articulaciones, { $samples } muestras a { $rate } Hz durante { $span } s
workbench-log-against = frente al brazo nominal de { $config }, articulaciones emparejadas { $pairing }
workbench-log-by-name = por nombre
workbench-log-by-order = por orden
workbench-log-table = fricción ajustada al registro
workbench-log-joint = articulación
workbench-log-coulomb = Coulomb
workbench-log-viscous = viscosa
workbench-log-offset = término constante
workbench-log-samples = muestras
workbench-log-rms-left = rms restante
workbench-log-payload = carga útil en la punta: { $mass } kg
workbench-log-clamped-coulomb = la fricción de Coulomb de { $joint }, ajustada en { $value }, pasa a 0 en la planta
workbench-log-clamped-viscous = la fricción viscosa de { $joint }, ajustada en { $value }, pasa a 0 en la planta
workbench-log-clamped-payload = la carga útil ajustada en { $value } kg pasa a 0 en la planta
workbench-log-use = Usar como planta
workbench-log-use-hover = la planta pasa a ser la del registro: este brazo, la carga útil ajustada y la fricción ajustada de cada articulación. Los controladores se ejecutan entonces con el brazo que se grabó
workbench-log-used = la planta es ahora la que describe { $origin }
workbench-log-plot-joint = articulación
workbench-log-residual = r, el residuo
workbench-log-dhat = d_hat de { $law }, reproducido
workbench-log-friction = la fricción ajustada
workbench-log-replay-note = d_hat: el observador de { $law } alimentado con las posiciones y velocidades del registro frente a la referencia de esta configuración, adaptándose como en la simulación (lo que habría estimado, no lo que hizo el controlador del brazo)
workbench-log-method = r = tau − (M0 q'' + C0 q' + G0) con el modelo nominal; q' y q'' de una cuadrática ajustada en ±{ $ms } ms alrededor de cada muestra (centrada: el filtro no añade retraso). La fricción se ajusta donde una articulación se mueve en un sentido a más de { $speed } rad/s; ± un error estándar
workbench-log-other-arm = el ajuste se hizo con otro brazo: ajusta de nuevo con esta configuración antes de usarlo como planta
