# views: es
# Las barras sobre las vistas, la columna de gráficas, la tabla de métricas, la leyenda de la vista del brazo.

## La barra superior: el transporte
views-play = Reproducir
views-pause = Pausa
views-play-hover = Espacio
views-step = Avanzar
views-step-hover = un periodo de control (flecha derecha)
views-reset = Reiniciar
views-reset-hover = volver a t = 0 (Retroceso)
views-reset-embed-hover = volver a t = 0
views-speed = velocidad
views-speed-hover = ] la duplica, [ la reduce a la mitad
views-run-to-end = Ejecutar hasta { $horizon } s
views-run-to-end-hover = simular hasta el final del horizonte de las métricas lo más rápido posible
views-full-app-link-hover = la aplicación completa con esta configuración
views-dismiss = descartar

## La barra superior: la lectura
views-readout = t = { $time } s   { $factor }x tiempo real   { $fps } fotogramas/s   app { $app } ms (máx. { $max })
views-readout-recording = grabando un clip: la vista en vivo espera
views-readout-hover =
    tiempo simulado; factor de tiempo real medido; fotogramas por segundo (intervalo mediano de los últimos 60 fotogramas); el tiempo de CPU propio de la aplicación por fotograma, simulación incluida (mediana y máximo de los últimos 60 fotogramas; la teselación, el pintado y la GPU se suman aparte)

## El menú Lecciones
views-lessons = Lecciones
views-lesson-does-not-check = { $title } (no supera la comprobación)
views-lesson-loading = { $title } (cargando…)
views-record-lesson = Grabar una lección…
views-record-lesson-hover = escribir una lección en la aplicación: cada paso conserva los ajustes, las vistas y el texto que le des
views-open-lesson-file = Abrir un archivo de lección…
views-open-lesson-file-hover = el JSON de una lección (assets/lesson.schema.json); soltarlo sobre la ventana también lo abre

## Guardar PNG
views-save-png = Guardar PNG
views-save-png-hover = una imagen para un material de clase: las gráficas con rótulos de ejes, unidades y leyenda, en la ventana de tiempo que muestran

## Grabar (un clip)
views-record = Grabar
views-record-hover = un GIF animado del brazo y las gráficas desde el instante actual, exacto por fotograma: el fotograma k muestra t0 + k / fps
views-record-nothing-shown = no se muestra ninguna vista del brazo ni gráfica
views-recording-progress = grabando { $frame }/{ $frames }
views-record-cancel = Cancelar
views-record-duration = duración
views-record-fps = fotogramas por segundo
views-record-frames =
    { $count ->
        [one] { $count } fotograma
       *[other] { $count } fotogramas
    }
views-record-start = Empezar a grabar

## Las hojas de una pantalla estrecha
views-sheet-controls = Controles
views-sheet-lesson = Lección
views-sheet-menu = Menú
views-sheet-hide = Ocultar
views-sheet-hide-hover = volver a las vistas

## La vista del brazo
views-arm-view = vista del brazo
views-arm-splitter = ancho de la vista del brazo (arrastrar, o teclas de flecha)
views-follow = seguir
views-follow-hover = La herramienta va adonde pongas su objetivo: arrastra el disco amarillo, o mantén pulsadas W A S D (y Q E en 3D) con el foco en la vista. Las ejecuciones se reinician sobre él; desactivado: la referencia anterior
views-robot-shape = forma del robot
views-robot-shape-hover = Dibujar las mallas del robot a partir de su URDF (los brazos son líneas finas que las atraviesan); desactivado: cápsulas
views-path-moved = la trayectoria de la herramienta se desplazó ({ $x }, { $y }, { $z }) m
views-arm-legend-push = ctrl-arrastrar (cmd-arrastrar) o mantener pulsado un brazo: empujarlo
views-arm-legend-follow = amarillo: el objetivo seguido (arrastrar su disco, o W A S D Q E: la herramienta va hacia allí)
views-arm-legend-path = amarillo: la trayectoria de la herramienta (arrastrar su disco para moverla)
views-arm-legend-scrubbed = en el historial: t = { $time } s (ahora { $now } s)   fantasma: pose deseada{ $path }
views-arm-legend-time = t = { $time } s   fantasma: pose deseada{ $path }
views-arm-legend-time-zoom = t = { $time } s   fantasma: pose deseada{ $path }   arrastrar: desplazar, rueda o pellizco: zoom
views-arm-legend-turn = arrastrar: girar, mayús-arrastrar o dos dedos: desplazar, rueda o pellizco: zoom
views-arm-legend-pinned = brazos tenues: diseños fijados { $designs }

## La columna de gráficas
views-plots-menu = gráficas
views-plots-menu-hover = qué gráficas dibuja la columna
views-plots-menu-disabled-hover = el paso de la lección elige las gráficas; ciérrala para elegirlas
views-plots-scrolling = desplazamiento
views-plots-window = ventana
views-plots-full-history = historial completo
views-plots-joint = articulación { $joint } ({ $style })
views-plots-joint-note = articulación { $joint } { $style }
views-plots-only-joint-1 = solo la articulación 1
views-plots-all-joints = todas las articulaciones
views-plots-smooth = suavizado
views-plots-smooth-hover = líneas con antialiasing, paneles rellenos y fondos de gráfica rellenos. Desactivado por defecto cuando la página o la ventana no tiene GPU (un renderizador por software como SwiftShader): allí ocupan la mayor parte de cada fotograma, y desactivarlos aproximadamente triplica la tasa de fotogramas
views-plots-scrubbed-time = instante del historial
views-plot-caption = { $title } ({ $unit })
views-line-solid = continua
views-line-dashed = discontinua
views-line-dotted = punteada
views-line-short-dashes = guiones cortos
views-line-sparse-dots = puntos dispersos
views-line-long-dashes = guiones largos
views-line-dense-dots = puntos densos

## La línea de tiempo
views-timeline-time = tiempo
views-timeline-time-hover = recorrer el historial guardado (o arrastrar sobre cualquier gráfica): las gráficas marcan el instante, la vista del brazo muestra ese momento y «Bifurcar aquí» reinicia todas las ejecuciones desde allí
views-timeline-fork = Bifurcar aquí
views-timeline-fork-hover = volver a este instante en todas las ejecuciones y continuar desde allí con las ganancias actuales; el historial anterior se conserva
views-timeline-live = En vivo
views-timeline-live-hover = volver al instante más reciente
views-timeline-hint = arrastra el deslizador de tiempo o una gráfica para recorrer el historial

## La tabla de métricas
views-metrics-per-joint = por articulación, la articulación 1 arriba
views-metrics-per-shown-joint = por articulación: articulaciones { $joints } (las que muestran las gráficas)
views-metrics-over = Métricas en [0, { $horizon } s]; { $which }
views-metrics-over-partial = Métricas en [0, { $horizon } s] (parciales: aún no se ha alcanzado el horizonte); { $which }
views-metrics-controller = controlador
views-metrics-cost = coste
views-metrics-cost-hover = milisegundos de reloj por segundo simulado de esta ejecución, medidos mientras se calcula aquí, en esta máquina y en este navegador, desde que la ejecución (re)comenzó
views-metrics-versus = frente a { $design }
views-metrics-versus-hover = el diseño fijado '{ $design }' en t = { $time } s; cada celda: su valor y, después, el cambio de la ejecución en vivo respecto a él (verde: mejor, rojo: peor, según la peor articulación)
views-metrics-l2-held = se cumple, B/J_s { $margin }
views-metrics-l2-not-held = NO se cumple
views-metrics-path-warning = trayectoria: { $warning }
views-metrics-diverged = { $controller }: { $divergence } — esta ejecución se detuvo; las demás continúan

## Las afirmaciones del artículo
views-claims-intro = Las afirmaciones del artículo (sección { $section }) junto a esta ejecución{ $differs }. Se cumple: una cifra o un cociente leído en las gráficas del artículo (~x) dentro de un factor { $slack } de ella, en cualquier sentido; una cota del artículo (<= x) tal como se enuncia; 'ours' marca un umbral nuestro donde el artículo no da cifra; la proporción del observador (> 1: el observador ayuda, < 1: perjudica) no es una afirmación. El modelo es el coherente (véase '{ controls-section-faithfulness }' en el panel izquierdo): donde una afirmación no se cumple, la cifra del artículo no se deduce de él.
views-claims-differs = {" "}(la configuración difiere del preajuste al que se refieren las cifras del artículo)
views-claims-claim = afirmación
views-claims-expected = esperado
views-claims-measured = medido
views-claims-verdict = veredicto
views-claims-table = las afirmaciones del artículo junto a las cifras medidas
views-claims-assumes = supone { $assumes }
views-claims-so-far = { $verdict } (por ahora)
views-claims-baseline = Las comparaciones con una referencia base suponen { $gains }.
views-verdict-held = se cumple
views-verdict-not-held = no se cumple
views-verdict-not-measured = no medido
views-verdict-reference = como referencia
views-metrics-table = las métricas de cada ejecución

## The paper's claims by id (src/app/lang/messages.rs).
claim-pd-overshoot = sobreimpulso de PD de unos 0.1 rad (max |e|)
claim-smc-overshoot = sobreimpulso de SMC de unos 0.03 rad (max |e|)
claim-proposed-overshoot = sobreimpulso del propuesto de unos 0.01 rad (max |e|)
claim-proposed-vs-pd = el propuesto, 10x más preciso que PD (max |e|)
claim-proposed-vs-smc = el propuesto, 3.3x más preciso que SMC (max |e|)
claim-proposed-precision = precisión en régimen permanente del propuesto de 5e-5 rad (max |e| tras 2 s)
claim-share-e-after-2s = proporción del observador (L2 sin observador / propuesto): max |e| tras 2 s
claim-share-e = proporción del observador (L2 sin observador / propuesto): max |e|
claim-torque-bound = amplitud del par del propuesto en régimen permanente dentro de 10 N m
claim-torque-vs-pd = amplitud del par del propuesto en régimen permanente, 1/5 de la de PD
claim-torque-vs-smc = amplitud del par del propuesto en régimen permanente, 1/40 de la de SMC
claim-smc-e-joint-1 = error de posición máximo de SMC en la articulación 1: 0.125 rad
claim-smc-e-joint-2 = error de posición máximo de SMC en la articulación 2: 0.1155 rad
claim-proposed-e-joint-1 = error de posición máximo del propuesto en la articulación 1: 6e-3 rad
claim-proposed-e-joint-2 = error de posición máximo del propuesto en la articulación 2: 9.5e-3 rad
claim-e-vs-smc-joint-1 = error de posición 1/20 del de SMC, articulación 1
claim-e-vs-smc-joint-2 = error de posición 1/11 del de SMC, articulación 2
claim-smc-de-joint-1 = error de velocidad de SMC tras 0.15 s, articulación 1: 0.6 rad/s
claim-smc-de-joint-2 = error de velocidad de SMC tras 0.15 s, articulación 2: 0.65 rad/s
claim-proposed-de = error de velocidad del propuesto tras 0.15 s: 0.07 rad/s
claim-share-de = proporción del observador (L2 sin observador / propuesto): max |e'| > 0.15 s
claim-de-vs-smc-joint-1 = error de velocidad 8.57x menor que el de SMC, articulación 1
claim-de-vs-smc-joint-2 = error de velocidad 9.57x menor que el de SMC, articulación 2
claim-observer-vs-conventional = observador adaptativo 4x más preciso que el convencional (RMS d_hat - d)
claim-peak-torque-vs-smc = par máximo 6x menor que el de SMC
claim-smooth-control = control suave: índice de chattering de SMC / el del propuesto (el artículo no da cifra)
claim-expected-ours = ours: >= { $at_least }
claim-baselines = { $gains } (nuestras: el artículo no da ninguna)
claim-baseline-pd = PD Kp = { $kp } N m/rad, Kd = { $kd } N m s/rad
claim-baseline-smc-layer = SMC K = { $k } N m, capa límite { $layer } rad/s
claim-baseline-smc-exact = SMC K = { $k } N m, sgn exacto
